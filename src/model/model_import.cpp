// Model import: the XML rewrite before MuJoCo 2.2.2 parses a file, and the tables read from
// it. See include/snarc/model/model_import.hpp for the rules.
#include "snarc/model/model_import.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "model_checks.hpp"
#include "snarc/io/input_limit.hpp"

namespace snarc::model {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("snarc::model: '" + path + "': " + what);
}

std::string attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

// Every element below (and including) e, depth first.
void each(XMLElement* e, const std::function<void(XMLElement*)>& f) {
  for (XMLElement* c = e->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();  // f may delete attributes, never c itself
    each(c, f);
    c = next;
  }
  f(e);
}

std::vector<XMLElement*> all(XMLElement* root, const char* name) {
  std::vector<XMLElement*> v;
  each(root, [&](XMLElement* e) {
    if (!name || std::string(e->Name()) == name) v.push_back(e);
  });
  return v;
}

// A regular file (not a FIFO, device or directory).
bool regular(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Every file the import reads or lets MuJoCo read (the model, its includes, meshes and other
// assets) must be a regular file within input_limit_bytes(); `what` names its role.
void check_input_file(const fs::path& p, const std::string& main, const std::string& what) {
  std::error_code ec;
  if (fs::exists(p, ec) && !fs::is_regular_file(p, ec))
    fail(main, what + " '" + p.string() + "' is not a regular file (a FIFO, device, socket or folder): model files, "
                                          "includes and meshes are read from regular files only");
  const std::uintmax_t size = fs::file_size(p, ec);
  if (!ec && size > input_limit_bytes())
    fail(main, what + " '" + p.string() + "' is " + std::to_string(size) + " bytes, above the input limit of " +
                   std::to_string(input_limit_bytes()) + " bytes; set SNARC_MAX_INPUT_BYTES to raise it");
}

void load_doc(XMLDocument& doc, const fs::path& p, const std::string& main, const std::string& what) {
  check_input_file(p, main, what);
  if (!regular(p)) fail(main, what + " '" + p.string() + "' not found");
  std::ifstream f(p, std::ios::binary);
  // At most limit + 1 bytes, so that a file that grows after the check cannot exhaust memory.
  std::string text, chunk(1u << 16, '\0');
  while (f && text.size() <= input_limit_bytes()) {
    f.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(f.gcount()));
  }
  if (f.bad()) fail(main, "cannot read '" + p.string() + "'");
  if (text.size() > input_limit_bytes())
    fail(main, what + " '" + p.string() + "' grew above the input limit of " + std::to_string(input_limit_bytes()) +
                   " bytes while read; set SNARC_MAX_INPUT_BYTES to raise it");
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(main, "'" + p.string() + "': XML error: " + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
}

// Replaces every <include file> below `e` by the children of the included file's root,
// recursively. Paths are relative to the including file, else to the main file.
void inline_includes(XMLDocument& doc, XMLElement* e, const fs::path& dir, const fs::path& main_dir,
                     const std::string& main, std::vector<fs::path>& stack, ImportedModel& out) {
  for (XMLElement* c = e->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    if (std::string(c->Name()) != "include") {
      inline_includes(doc, c, dir, main_dir, main, stack, out);
      c = next;
      continue;
    }
    const std::string file = attr(c, "file");
    if (file.empty()) fail(main, "<include> without a file attribute (line " + std::to_string(c->GetLineNum()) + ")");
    fs::path p = fs::path(file).is_absolute() ? fs::path(file) : dir / file;
    if (!fs::exists(p) && !fs::path(file).is_absolute()) p = main_dir / file;
    p = p.lexically_normal();
    if (!fs::exists(p)) fail(main, "included file '" + file + "' not found (line " + std::to_string(c->GetLineNum()) + ")");
    if (std::find(stack.begin(), stack.end(), fs::weakly_canonical(p)) != stack.end())
      fail(main, "include cycle through '" + p.string() + "'");
    if (stack.size() > 32) fail(main, "includes nested deeper than 32");
    XMLDocument sub;
    load_doc(sub, p, main, "included file");
    XMLElement* root = sub.RootElement();
    if (!root) fail(main, "'" + p.string() + "' is empty");
    stack.push_back(fs::weakly_canonical(p));
    inline_includes(sub, root, p.parent_path(), main_dir, main, stack, out);
    stack.pop_back();
    // Relative asset files of an included file are made absolute (they were relative to it).
    XMLNode* after = c;
    for (XMLElement* k = root->FirstChildElement(); k; k = k->NextSiblingElement()) {
      XMLNode* copy = k->DeepClone(&doc);
      e->InsertAfterChild(after, copy);
      after = copy;
    }
    e->DeleteChild(c);
    out.rewrites.push_back("inlined <include file=\"" + file + "\">");
    c = next;
  }
}

// Per-class defaults of MJCF: class name -> <default> element; parent classes by nesting.
struct Defaults {
  std::map<std::string, XMLElement*> cls;
  void collect(XMLElement* root) {
    for (XMLElement* d : all(root, "default")) {
      std::string name = attr(d, "class");
      const auto* parent = d->Parent() ? d->Parent()->ToElement() : nullptr;
      if (name.empty() && !(parent && std::string(parent->Name()) == "default")) name = "main";
      if (!name.empty()) cls[name] = d;
    }
  }
  // The class that applies to element e: its own class, else the nearest childclass above.
  static std::string class_of(const XMLElement* e) {
    if (const char* c = e->Attribute("class")) return c;
    for (const XMLNode* n = e->Parent(); n; n = n->Parent()) {
      const XMLElement* pe = n->ToElement();
      if (pe && pe->Attribute("childclass")) return pe->Attribute("childclass");
    }
    return "main";
  }
  // Attribute `a` of an element of kind `tag`, resolved through the default classes.
  std::string resolve(const XMLElement* e, const char* tag, const char* a) const {
    if (const char* v = e->Attribute(a)) return v;
    auto it = cls.find(class_of(e));
    for (const XMLElement* d = it == cls.end() ? nullptr : it->second; d;) {
      if (const XMLElement* k = d->FirstChildElement(tag); k && k->Attribute(a)) return k->Attribute(a);
      const XMLNode* p = d->Parent();
      d = p && p->ToElement() && std::string(p->ToElement()->Name()) == "default" ? p->ToElement() : nullptr;
    }
    return "";
  }
};

bool two_numbers(const std::string& s, double& a, double& b) {
  std::istringstream is(s);
  return static_cast<bool>(is >> a >> b);
}

std::string num(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

const char* const kActuatorTags[] = {"general", "motor", "position", "velocity", "intvelocity", "damper",
                                     "cylinder", "muscle", "adhesion", "plugin"};

bool is_actuator_tag(const std::string& t) {
  return std::any_of(std::begin(kActuatorTags), std::end(kActuatorTags), [&](const char* k) { return t == k; });
}

// Asset directories of an MJCF model (compiler meshdir / texturedir / assetdir).
struct AssetDirs {
  fs::path mesh, texture;
};

fs::path resolve_asset(const std::string& file, const fs::path& dir) {
  if (file.rfind("package://", 0) == 0) return {};
  const fs::path f(file);
  return f.is_absolute() ? f : dir / f;
}

// True when body `b` or a body above it has a joint: its inertia enters the joint-space
// dynamics. A body welded to the world (no joint up to <worldbody>) only adds to the world.
bool body_moves(const XMLElement* b) {
  for (; b && std::string(b->Name()) == "body"; b = b->Parent() ? b->Parent()->ToElement() : nullptr)
    if (b->FirstChildElement("joint") || b->FirstChildElement("freejoint")) return true;
  return false;
}

// True when geom g has zero mass by its own or its class's mass="0" / density="0".
bool geom_massless(const XMLElement* g, const Defaults& defs) {
  double v = 1;
  const std::string mass = defs.resolve(g, "geom", "mass");
  if (!mass.empty()) return std::istringstream(mass) >> v && v == 0;
  const std::string density = defs.resolve(g, "geom", "density");
  return !density.empty() && std::istringstream(density) >> v && v == 0;
}

// MJCF: skip missing mesh/texture/skin files; refuse when a skipped mesh carried inertia that
// moves (a body with a joint at or above it, no <inertial>, and a geom of non-zero mass).
void skip_missing_assets_mjcf(XMLElement* root, const fs::path& model_dir, const std::string& main,
                              const Defaults& defs, ImportedModel& out) {
  AssetDirs dirs{model_dir, model_dir};
  std::string inertiafromgeom = "auto";
  for (XMLElement* c : all(root, "compiler")) {
    if (c->Attribute("assetdir")) dirs.mesh = dirs.texture = model_dir / attr(c, "assetdir");
    if (c->Attribute("meshdir")) dirs.mesh = model_dir / attr(c, "meshdir");
    if (c->Attribute("texturedir")) dirs.texture = model_dir / attr(c, "texturedir");
    if (c->Attribute("inertiafromgeom")) inertiafromgeom = attr(c, "inertiafromgeom");
  }
  std::set<std::string> dropped_mesh, dropped_tex;
  std::size_t missing = 0, package = 0;
  for (XMLElement* a : all(root, "asset")) {
    for (XMLElement* k = a->FirstChildElement(); k;) {
      XMLElement* next = k->NextSiblingElement();
      const std::string tag = k->Name();
      const std::string file = attr(k, "file");
      const bool asset = tag == "mesh" || tag == "texture" || tag == "skin" || tag == "hfield";
      if (asset && !file.empty()) {
        const fs::path p = resolve_asset(file, tag == "texture" ? dirs.texture : dirs.mesh);
        if (!p.empty()) check_input_file(p, main, "<" + tag + "> file");
        if (p.empty() || !regular(p)) {
          if (tag == "hfield") fail(main, "height field file '" + file + "' not found: it is collision geometry; supply it");
          (p.empty() ? package : missing) += 1;
          std::string name = attr(k, "name");
          if (name.empty()) name = fs::path(file).stem().string();
          (tag == "texture" ? dropped_tex : dropped_mesh).insert(name);
          a->DeleteChild(k);
        }
      }
      k = next;
    }
  }
  if (dropped_mesh.empty() && dropped_tex.empty()) return;
  // Geoms using a dropped mesh go; materials lose a dropped texture.
  std::size_t geoms = 0, static_geoms = 0;
  for (XMLElement* g : all(root, "geom")) {
    if (!g->Attribute("mesh") || !dropped_mesh.count(attr(g, "mesh"))) continue;
    XMLElement* body = g->Parent() ? g->Parent()->ToElement() : nullptr;
    const bool has_inertial = body && body->FirstChildElement("inertial");
    const bool is_body = body && std::string(body->Name()) == "body";
    const bool from_geom = inertiafromgeom == "true" || (inertiafromgeom != "false" && !has_inertial && is_body);
    const bool moves = is_body && body_moves(body);
    if (from_geom && !moves && is_body) ++static_geoms;
    if (from_geom && moves && !geom_massless(g, defs))
      fail(main, "body '" + (body ? attr(body, "name") : std::string("?")) + "' takes its inertia from mesh '" +
                     attr(g, "mesh") + "', whose file is missing: add an <inertial> to the body or supply the mesh");
    g->Parent()->DeleteChild(g);
    ++geoms;
  }
  for (XMLElement* m : all(root, "material"))
    if (m->Attribute("texture") && dropped_tex.count(attr(m, "texture"))) m->DeleteAttribute("texture");
  // Defaults may name a dropped mesh too.
  for (XMLElement* d : all(root, "default"))
    for (XMLElement* g = d->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom"))
      if (g->Attribute("mesh") && dropped_mesh.count(attr(g, "mesh"))) g->DeleteAttribute("mesh");
  std::ostringstream o;
  o << "skipped " << (missing + package) << " asset file(s) not found (" << package
    << " ROS package:// URIs); " << geoms
    << " geom(s) using them dropped: their contacts are lost, the dynamics are not (every such body that moves has an"
    << " <inertial> or the geom has no mass)";
  if (static_geoms > 0)
    o << "; " << static_geoms << " of them in bodies welded to the world, whose mass does not enter the dynamics";
  out.notes.push_back(o.str());
}

// MJCF: the attributes MuJoCo 2.2.2 does not know; joint actuator ranges kept for the limits.
void rewrite_newer_mjcf(XMLElement* root, const Defaults& defs, std::map<std::string, std::string>& frc,
                        ImportedModel& out) {
  // Joint actuatorfrcrange: resolved through the defaults before the attributes go.
  for (XMLElement* j : all(root, "joint")) {
    const auto* parent = j->Parent() ? j->Parent()->ToElement() : nullptr;
    if (parent && std::string(parent->Name()) == "default") continue;
    const std::string r = defs.resolve(j, "joint", "actuatorfrcrange");
    const std::string lim = defs.resolve(j, "joint", "actuatorfrclimited");
    if (!r.empty() && lim != "false") frc[attr(j, "name")] = r;
  }
  std::map<std::string, std::size_t> dropped;
  each(root, [&](XMLElement* e) {
    const std::string tag = e->Name();
    auto drop = [&](const char* a) {
      if (e->Attribute(a)) {
        e->DeleteAttribute(a);
        ++dropped[tag + " " + a];
      }
    };
    if (tag == "joint") {
      drop("actuatorfrcrange");
      drop("actuatorfrclimited");
      drop("actuatorgravcomp");
    } else if (tag == "body") {
      drop("gravcomp");
    } else if (is_actuator_tag(tag)) {
      drop("kv");
      drop("dampratio");
      drop("inheritrange");
      drop("actdim");
    } else if (tag == "option" && attr(e, "integrator") == "implicitfast") {
      e->SetAttribute("integrator", "implicit");
      out.rewrites.push_back("option integrator=\"implicitfast\" -> \"implicit\" (snarc's RK4 stepping ignores it)");
    }
  });
  for (const auto& [what, n] : dropped)
    out.rewrites.push_back("dropped " + what + " (" + std::to_string(n) + "x; newer than MuJoCo 2.2.2)");
  // autolimits: current MuJoCo defaults to true; 2.2.2 to false (and then refuses a bare range).
  bool set = false;
  for (XMLElement* c : all(root, "compiler")) set = set || c->Attribute("autolimits");
  if (!set) {
    XMLElement* c = root->FirstChildElement("compiler");
    if (!c) {
      c = root->GetDocument()->NewElement("compiler");
      root->InsertFirstChild(c);
    }
    c->SetAttribute("autolimits", "true");
    out.rewrites.push_back("compiler autolimits=\"true\" added (the default of current MuJoCo)");
  }
}

// MJCF: the actuators leave the dynamics; keyframes and sensors that refer to them follow.
void remove_actuators_mjcf(XMLElement* root, ImportedModel& out) {
  std::size_t n = 0;
  for (XMLElement* a : all(root, "actuator")) {
    auto* parent = a->Parent();
    if (parent && parent->ToElement() && std::string(parent->ToElement()->Name()) == "default") continue;
    while (XMLElement* k = a->FirstChildElement()) {
      a->DeleteChild(k);
      ++n;
    }
  }
  std::size_t keys = 0;
  for (XMLElement* k : all(root, "key")) {
    if (k->Attribute("ctrl") || k->Attribute("act")) ++keys;
    k->DeleteAttribute("ctrl");
    k->DeleteAttribute("act");
  }
  std::size_t sensors = 0;
  for (XMLElement* s : all(root, "sensor"))
    for (XMLElement* k = s->FirstChildElement(); k;) {
      XMLElement* next = k->NextSiblingElement();
      if (k->Attribute("actuator")) s->DeleteChild(k), ++sensors;
      k = next;
    }
  if (n > 0)
    out.rewrites.push_back("removed " + std::to_string(n) +
                           " model actuator(s) from the dynamics: the only torque is snarc's");
  if (keys > 0) out.rewrites.push_back("removed ctrl/act of " + std::to_string(keys) + " keyframe(s) (no actuators left)");
  if (sensors > 0) out.rewrites.push_back("removed " + std::to_string(sensors) + " actuator sensor(s)");
}

// URDF: skip missing meshes (MuJoCo looks up a URDF mesh by its file name in meshdir).
struct UrdfLimits {
  double effort = kNone, velocity = kNone;
};

void prepare_urdf(XMLElement* root, const fs::path& model_dir, const std::string& main,
                  std::map<std::string, UrdfLimits>& lim, ImportedModel& out) {
  // A xacro file is a macro source, not a URDF: MuJoCo would only say a joint lacks its links.
  each(root, [&](XMLElement* e) {
    const std::string tag = e->Name();
    if (tag.rfind("xacro:", 0) == 0)
      fail(main, "line " + std::to_string(e->GetLineNum()) + ": <" + tag +
                     "> is a xacro macro, not URDF: expand it first (ROS: xacro " + fs::path(main).filename().string() +
                     " > robot.urdf) and give snarc the .urdf");
  });
  fs::path meshdir = model_dir;
  for (XMLElement* mj : all(root, "mujoco"))
    for (XMLElement* c = mj->FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler"))
      if (c->Attribute("meshdir")) meshdir = model_dir / attr(c, "meshdir");
  std::size_t missing = 0, package = 0, removed = 0;
  for (XMLElement* link : all(root, "link")) {
    const bool inertial = link->FirstChildElement("inertial");
    for (const char* part : {"visual", "collision"}) {
      for (XMLElement* v = link->FirstChildElement(part); v;) {
        XMLElement* next = v->NextSiblingElement(part);
        const XMLElement* g = v->FirstChildElement("geometry");
        const XMLElement* m = g ? g->FirstChildElement("mesh") : nullptr;
        if (m) {
          const std::string file = attr(m, "filename");
          const bool pkg = file.rfind("package://", 0) == 0;
          const fs::path p = meshdir / fs::path(file).filename();
          check_input_file(p, main, "mesh file");
          if (!regular(p)) {
            if (!inertial && std::string(part) == "collision")
              fail(main, "link '" + attr(link, "name") + "' has no <inertial> and its collision mesh '" + file +
                             "' is missing: add an <inertial> or supply the mesh");
            (pkg ? package : missing) += 1;
            link->DeleteChild(v);
            ++removed;
          }
        }
        v = next;
      }
    }
  }
  if (removed > 0) {
    std::ostringstream o;
    o << "skipped " << removed << " mesh file(s) not found in " << meshdir.string() << " (" << package
      << " ROS package:// URIs); their visual/collision elements were dropped: contacts are lost, the dynamics are not";
    out.notes.push_back(o.str());
  }
  // Elements MuJoCo 2.2.2 does not model, stated once each.
  std::string mimics;
  for (XMLElement* j : all(root, "joint"))
    if (const XMLElement* mm = j->FirstChildElement("mimic"))
      mimics += (mimics.empty() ? "" : ", ") + attr(j, "name") + " (of " + attr(mm, "joint") + ")";
  if (!mimics.empty())
    out.notes.push_back("URDF <mimic> is not modelled by MuJoCo 2.2.2: " + mimics +
                        " does not follow its leader: it moves on its own (passive unless driven; an MJCF <equality><joint> couples them)");
  if (const std::size_t t = all(root, "transmission").size(); t > 0)
    out.notes.push_back("URDF: " + std::to_string(t) + " <transmission> element(s) ignored (snarc applies joint torques itself)");
  for (XMLElement* j : all(root, "joint")) {
    const XMLElement* l = j->FirstChildElement("limit");
    if (!l || !j->Attribute("name")) continue;
    UrdfLimits u;
    if (l->Attribute("effort")) u.effort = l->DoubleAttribute("effort", kNone);
    if (l->Attribute("velocity")) u.velocity = l->DoubleAttribute("velocity", kNone);
    lim[attr(j, "name")] = u;
  }
}

std::string to_string(XMLDocument& doc) {
  tinyxml2::XMLPrinter pr;
  doc.Print(&pr);
  return pr.CStr();
}

// Compiles an XML text through a VFS file placed in the model's own folder (so relative
// asset paths resolve as they would for the original file).
mjModel* compile_text(const std::string& xml, const std::string& path, bool urdf, std::string& err) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  const std::string name = (dir / (urdf ? "snarc_import.urdf" : "snarc_import.xml")).string();
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    err = "cannot create the in-memory model file";
    return nullptr;
  }
  const int i = mj_findFileVFS(vfs.get(), name.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[i]));
  std::array<char, 1024> e{};
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), e.data(), static_cast<int>(e.size()));
  err = e.data();
  mj_deleteVFS(vfs.get());
  return m;
}

// What to do about the MuJoCo load errors real robot files meet most.
std::string load_hint(const std::string& err, bool urdf) {
  if (err.find("mass and inertia of moving bodies must be larger than mjMINVAL") != std::string::npos)
    return urdf ? " -- that link moves and has no mass: give it an <inertial> (a virtual link between two joints "
                  "too), or bound every link's mass with <mujoco><compiler boundmass=\"1e-4\" "
                  "boundinertia=\"1e-8\"/></mujoco> inside <robot>"
                : " -- that body moves and has no mass: give it an <inertial>, or <compiler boundmass=\"1e-4\" "
                  "boundinertia=\"1e-8\"/>";
  return "";
}

// True when e or an element above it only draws the model: nothing in it enters the dynamics.
bool draws_only(const XMLElement* e) {
  static const std::set<std::string> kDraw{"texture", "material", "light", "camera", "visual", "skin"};
  for (; e; e = e->Parent() ? e->Parent()->ToElement() : nullptr)
    if (kDraw.count(e->Name())) return true;
  return false;
}

// The element named `name` that starts on `line` of the text doc was parsed from.
XMLElement* element_at(XMLElement* root, const std::string& name, int line) {
  XMLElement* found = nullptr;
  each(root, [&](XMLElement* e) {
    if (!found && e->GetLineNum() == line && name == e->Name()) found = e;
  });
  return found;
}

// MJCF: what MuJoCo 2.2.2's schema check refuses inside elements that only draw the model
// (newer texture/material/light/camera/visual attributes, a material's <layer>) is dropped, one
// per compile as the check names it (at most 256). Anything else it refuses stays an error:
// it may change the dynamics. The document is re-parsed from its text so line numbers match.
void drop_newer_drawing_mjcf(XMLDocument& doc, const std::string& path, ImportedModel& out) {
  static const std::regex kSchema(R"(unrecognized (element|attribute: '([^']+)')\s*Element '([^']+)', line ([0-9]+))");
  std::map<std::string, std::size_t> dropped;
  for (int pass = 0; pass < 256; ++pass) {
    const std::string text = to_string(doc);
    std::string err;
    if (mjModel* m = compile_text(text, path, false, err)) {
      mj_deleteModel(m);
      break;
    }
    std::smatch g;
    if (!std::regex_search(err, g, kSchema)) break;
    doc.Parse(text.c_str());
    XMLElement* e = element_at(doc.RootElement(), g[3].str(), std::stoi(g[4].str()));
    if (!e || !draws_only(e)) break;
    if (g[2].matched) {
      e->DeleteAttribute(g[2].str().c_str());
      ++dropped[g[3].str() + " " + g[2].str()];
    } else {
      e->Parent()->DeleteChild(e);
      ++dropped["<" + g[3].str() + ">"];
    }
  }
  for (const auto& [what, n] : dropped)
    out.rewrites.push_back("dropped " + what + " (" + std::to_string(n) + "x; newer than MuJoCo 2.2.2, drawing only)");
}

const char* joint_type(int t) {
  switch (t) {
    case mjJNT_FREE: return "free";
    case mjJNT_BALL: return "ball";
    case mjJNT_SLIDE: return "slide";
    default: return "hinge";
  }
}

}  // namespace

std::uintmax_t input_limit_bytes() { return io::input_limit_from_env(); }

std::size_t ImportedModel::joint_index(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return i;
  throw std::runtime_error("snarc::model: '" + path + "': no joint named '" + name + "'; the model's joints are " +
                           joint_names());
}

std::string ImportedModel::actuator_hint() const {
  if (actuator_error.empty()) return "";
  return "; its <actuator> block was not read (MuJoCo 2.2.2: " + actuator_error + "), so no torque limit came from it";
}

std::string ImportedModel::joint_names() const {
  std::string s;
  for (const JointInfo& j : joints)
    if (j.type == std::string("hinge") || j.type == std::string("slide")) s += (s.empty() ? "" : ", ") + j.name;
  return s.empty() ? "(none)" : s;
}

ImportedModel import_model(const std::string& path) {
  ImportedModel out;
  out.path = path;
  const fs::path p(path);
  XMLDocument doc;
  load_doc(doc, p, path, "model file");
  XMLElement* root = doc.RootElement();
  if (!root) fail(path, "empty document");
  const std::string kind = root->Name();
  if (kind != "mujoco" && kind != "robot") fail(path, "root element <" + kind + ">: expected <mujoco> (MJCF) or <robot> (URDF)");
  out.urdf = kind == "robot";
  const fs::path dir = fs::absolute(p).parent_path();

  std::map<std::string, std::string> frc;
  std::map<std::string, UrdfLimits> urdf_lim;
  std::string with_actuators;
  if (out.urdf) {
    prepare_urdf(root, dir, path, urdf_lim, out);
  } else {
    std::vector<fs::path> stack{fs::weakly_canonical(p)};
    inline_includes(doc, root, dir, dir, path, stack, out);
    Defaults defs;
    defs.collect(root);
    rewrite_newer_mjcf(root, defs, frc, out);
    skip_missing_assets_mjcf(root, dir, path, defs, out);
    drop_newer_drawing_mjcf(doc, path, out);
    with_actuators = to_string(doc);
    root = doc.RootElement();
    remove_actuators_mjcf(root, out);
    drop_newer_drawing_mjcf(doc, path, out);
  }
  out.xml = to_string(doc);

  // The dynamics model (no actuators).
  std::string err;
  mjModel* m = compile_text(out.xml, path, out.urdf, err);
  if (!m) fail(path, "MuJoCo 2.2.2 cannot load it after the import rewrite: " + err + load_hint(err, out.urdf));
  std::unique_ptr<mjModel, void (*)(mjModel*)> hold(m, mj_deleteModel);
  check_compiled(m, path);
  const int key = m->nkey > 0 ? std::max(0, mj_name2id(m, mjOBJ_KEY, "home")) : -1;
  for (int j = 0; j < m->njnt; ++j) {
    JointInfo ji;
    const char* nm = mj_id2name(m, mjOBJ_JOINT, j);
    ji.name = nm ? nm : "";
    ji.type = joint_type(m->jnt_type[j]);
    const int dof = m->jnt_dofadr[j], qa = m->jnt_qposadr[j];
    ji.limited = m->jnt_limited[j] != 0;
    if (ji.limited) {
      ji.range_min = m->jnt_range[2 * j];
      ji.range_max = m->jnt_range[2 * j + 1];
    }
    ji.damping = m->dof_damping[dof];
    ji.armature = m->dof_armature[dof];
    ji.frictionloss = m->dof_frictionloss[dof];
    ji.home = key >= 0 ? m->key_qpos[key * m->nq + qa] : m->qpos0[qa];
    if (auto it = urdf_lim.find(ji.name); it != urdf_lim.end()) {
      if (it->second.effort > 0) {
        ji.torque_limit = it->second.effort;
        ji.torque_source = "URDF <limit effort>";
      }
      if (it->second.velocity > 0) ji.velocity_max = it->second.velocity;
    }
    if (auto it = frc.find(ji.name); it != frc.end()) {
      double lo = 0, hi = 0;
      if (two_numbers(it->second, lo, hi) && std::min(-lo, hi) > 0) {
        ji.torque_limit = std::min(-lo, hi);
        ji.torque_source = "joint actuatorfrcrange";
      }
    }
    out.joints.push_back(ji);
  }
  // Joints tied to another by an active <equality><joint> (both ends named).
  for (int e = 0; e < m->neq; ++e) {
    const int a = m->eq_obj1id[e], b = m->eq_obj2id[e];
    if (m->eq_type[e] != mjEQ_JOINT || !m->eq_active[e] || a < 0 || b < 0) continue;
    out.joints[static_cast<std::size_t>(a)].coupled_to = out.joints[static_cast<std::size_t>(b)].name;
    out.joints[static_cast<std::size_t>(b)].coupled_to = out.joints[static_cast<std::size_t>(a)].name;
  }
  if (key >= 0) out.notes.push_back(std::string("home position: keyframe '") +
                                    (mj_id2name(m, mjOBJ_KEY, key) ? mj_id2name(m, mjOBJ_KEY, key) : "0") + "'");

  // The actuators, read from a compile that still has them.
  if (!with_actuators.empty() && with_actuators != out.xml) {
    mjModel* ma = compile_text(with_actuators, path, false, err);
    if (!ma) {
      out.actuator_error = err;
      out.notes.push_back("the actuator block cannot be read by MuJoCo 2.2.2 (" + err +
                          "): no torque limits from actuators");
    } else {
      std::unique_ptr<mjModel, void (*)(mjModel*)> hold_a(ma, mj_deleteModel);
      for (int a = 0; a < ma->nu; ++a) {
        ActuatorInfo ai;
        const char* nm = mj_id2name(ma, mjOBJ_ACTUATOR, a);
        ai.name = nm ? nm : ("actuator " + std::to_string(a));
        const double gain = ma->actuator_gainprm[a * mjNGAIN], gear = std::fabs(ma->actuator_gear[6 * a]);
        const bool servo = ma->actuator_biastype[a] == mjBIAS_AFFINE;
        ai.kind = servo ? "position servo (kp " + num(gain) + ")" : (gain == 1.0 ? "motor" : "general (gain " + num(gain) + ")");
        double limit = kNone;
        if (ma->actuator_forcelimited[a]) {
          limit = std::min(-ma->actuator_forcerange[2 * a], ma->actuator_forcerange[2 * a + 1]) * gear;
          ai.limit = "forcerange x gear = " + num(limit);
        } else if (!servo && ma->actuator_biastype[a] == mjBIAS_NONE && ma->actuator_ctrllimited[a]) {
          limit = std::min(-ma->actuator_ctrlrange[2 * a], ma->actuator_ctrlrange[2 * a + 1]) * std::fabs(gain) * gear;
          ai.limit = "ctrlrange x gain x gear = " + num(limit);
        }
        if (ma->actuator_trntype[a] == mjTRN_TENDON) {
          const char* tn = mj_id2name(ma, mjOBJ_TENDON, ma->actuator_trnid[2 * a]);
          ai.target = std::string("tendon ") + (tn ? tn : "?") + " (no joint torque limit read from it)";
        } else if (ma->actuator_trntype[a] != mjTRN_JOINT) {
          ai.target = "a site or body transmission (no joint torque limit read from it)";
        }
        if (ma->actuator_trntype[a] == mjTRN_JOINT) {
          const int jid = ma->actuator_trnid[2 * a];
          const char* jn = mj_id2name(ma, mjOBJ_JOINT, jid);
          ai.joint = jn ? jn : "";
          for (JointInfo& ji : out.joints) {
            if (ji.name != ai.joint) continue;
            ji.actuators.push_back(ai.name);
            if (limit > 0 && ji.torque_source != "joint actuatorfrcrange") {
              // Several actuators on one joint add up.
              ji.torque_limit = ji.torque_source.empty() ? limit : ji.torque_limit + limit;
              ji.torque_source = "actuator " + ai.limit;
            }
          }
        }
        out.actuators.push_back(ai);
      }
    }
  }
  return out;
}

mjModel_* compile(const ImportedModel& im, std::string& warning) {
  mjModel* m = compile_text(im.xml, im.path, im.urdf, warning);
  if (!m) fail(im.path, "MuJoCo 2.2.2 cannot load it after the import rewrite: " + warning);
  return m;
}

std::string import_rules_text() {
  return "import rules (docs/mujoco.md):\n"
         "  - model actuators are deleted from the dynamics (keyframe ctrl and actuator sensors with them);\n"
         "    their forcerange x gear (motors: ctrlrange x gain x gear) is read first as the joint's torque limit\n"
         "  - torque limits: joint actuatorfrcrange, else actuators, else URDF <limit effort>; the scenario's\n"
         "    plant.joints[i].torque_limit overrides; velocity limits from URDF <limit velocity>\n"
         "  - missing mesh/texture files and ROS package:// URIs are skipped with one note (their geoms and\n"
         "    contacts go); a moving body whose inertia would come from a skipped mesh is an error\n"
         "  - newer than MuJoCo 2.2.2: implicitfast -> implicit; kv, dampratio, inheritrange, gravcomp dropped;\n"
         "    autolimits=\"true\" added when not set; what 2.2.2 does not know in drawing-only elements\n"
         "    (textures, materials, lights, cameras, <visual>) dropped; anything else it does not know is an error\n"
         "  - model damping is used unless plant.joints[i].damping is given\n"
         "  - <include> files are inlined, paths relative to the including file\n";
}

}  // namespace snarc::model
