// Loading: read and parse the file, apply the overrides, read every section, then ask the
// simulator whether the scenario can be built (certificate, workspace, ...).
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "schema.hpp"
#include "snarc/io/input_limit.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/sim/simulator.hpp"

namespace snarc::io {

namespace {

using detail::Context;
using detail::Map;
using detail::Value;

// A section's value, or an empty (null) node when the key is absent.
Value section(const Map& m, const Context& ctx, const std::string& key) {
  return m.has(key) ? m.get(key) : Value(ctx, YAML::Node(), key);
}

// The node that check_scenario's message names ("controllers[1] (tanh): ..."), for its line.
Value blame_for(const std::string& msg, const Value& root) {
  const YAML::Node& r = root.node();
  if (msg.rfind("controllers[", 0) == 0) {
    const std::size_t close = msg.find(']');
    if (close != std::string::npos) {
      const std::string idx = msg.substr(12, close - 12);
      try {
        const std::size_t i = std::stoul(idx);
        if (r["controllers"] && r["controllers"].IsSequence() && i < r["controllers"].size())
          return Value(root.context(), r["controllers"][i], "controllers[" + idx + "]");
      } catch (const std::exception&) {
      }
    }
  }
  for (const char* key : {"plant", "trajectory", "timing", "initial", "uncertainty"})
    if (msg.rfind(key, 0) == 0 && r[key]) return Value(root.context(), r[key], key);
  return Value(root.context(), YAML::Node(), "");
}

// Everything after parsing.
sim::Scenario read_tree(YAML::Node root, Context ctx, const std::vector<std::string>& overrides) {
  // Overrides first: the result is validated like the file.
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw ScenarioError(ctx.file, root.Mark().line + 1, root.Mark().column + 1, "", "a document that is not a mapping",
                        "a mapping with keys name, seed, timing, plant, trajectory, initial, uncertainty, controllers, tune");
  for (const auto& o : overrides) ctx.overrides.emplace_back(detail::apply_override_path(root, o), o);

  const Value top(ctx, root, "");
  const Map m(top, {"name", "seed", "timing", "plant", "trajectory", "initial", "uncertainty", "controllers", "tune"});
  sim::Scenario s{};
  s.source = ctx.file;
  m.string("name", s.name);
  m.uint64("seed", s.seed);
  detail::read_timing(section(m, ctx, "timing"), s);
  detail::read_plant(section(m, ctx, "plant"), s);
  detail::resolve_integration(section(m, ctx, "timing"), s);
  detail::read_trajectory(section(m, ctx, "trajectory"), s);
  detail::read_initial(section(m, ctx, "initial"), s);
  detail::read_uncertainty(section(m, ctx, "uncertainty"), s);
  if (!m.has("controllers")) m.require("controllers");
  detail::read_controllers(m.get("controllers"), s);
  if (m.has("tune")) detail::read_tune(m.get("tune"), s);

  // What only the simulator can tell (workspace, certificate along the trajectory, ...).
  const std::string why = sim::check_scenario(s);
  if (!why.empty()) {
    const YAML::Mark mk = blame_for(why, top).node().Mark();
    throw ScenarioError(ctx.file, mk.is_null() ? 0 : mk.line + 1, mk.is_null() ? 0 : mk.column + 1, "", "", "", why);
  }
  return s;
}

// yaml-cpp recurses once per nesting level without a limit: refuse absurd nesting (flow
// brackets, or indentation/dash chains) before parsing, so hostile input cannot overflow the stack.
bool too_deep(const std::string& text) {
  constexpr int kMax = 256;
  int depth = 0;
  char quote = 0;
  bool comment = false, line_start = true;
  int lead = 0;
  for (char c : text) {
    if (c == '\n') {
      comment = false;
      line_start = true;
      lead = 0;
      continue;
    }
    // Leading spaces and "- " chains count as block nesting.
    if (line_start && (c == ' ' || c == '-' || c == '\t')) {
      if (++lead > 4 * kMax) return true;
    } else {
      line_start = false;
    }
    if (comment) continue;
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '#') comment = true;
    else if (c == '"' || c == '\'') quote = c;
    else if (c == '[' || c == '{') {
      if (++depth > kMax) return true;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return false;
}

// The 1-based line where a second YAML document starts, 0 when there is none. Document markers
// ("---", "...") stand at column 0, even inside block scalars, so a line scan finds them.
// (yaml-cpp 0.7's LoadAll is not used: on some malformed inputs it never returns and grows
// without bound; fuzz_scenario found one of a dozen bytes.)
std::size_t second_document_line(const std::string& text) {
  bool content = false, ended = false;
  std::size_t line = 0, start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view l(text.data() + start, end - start);
    ++line;
    const auto marker = [&](std::string_view m) {
      return l.substr(0, 3) == m && (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    };
    const std::size_t first = l.find_first_not_of(" \t\r");
    const bool blank = first == std::string_view::npos || l[first] == '#';
    if (marker("---")) {
      if (content || ended) return line;
      const std::size_t rest = l.find_first_not_of(" \t\r", 3);
      content = rest != std::string_view::npos && l[rest] != '#';
    } else if (marker("...")) {
      ended = true;
    } else if (!blank && l[0] != '%') {
      if (ended) return line;
      content = true;
    }
    start = end + 1;
  }
  return 0;
}

}  // namespace

YAML::Node detail::parse_yaml_text(const std::string& text, const std::string& name, const std::string& what) {
  YAML::Node root;
  if (too_deep(text)) throw ScenarioError(name, 0, 0, "", "", "", "malformed YAML: nested deeper than 256 levels");
  // Malformed YAML: yaml-cpp's message with its position.
  // One document: a second one (after "---") would be silently ignored otherwise.
  if (const std::size_t line = second_document_line(text); line > 0)
    throw ScenarioError(name, static_cast<int>(line), 0, "", "", "",
                        "a second YAML document (after '---'): a " + what + " file holds exactly one");
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(name, e.mark.is_null() ? 0 : e.mark.line + 1, e.mark.is_null() ? 0 : e.mark.column + 1, "",
                        "", "", "malformed YAML: " + e.msg);
  }
  return root;
}

sim::Scenario load_scenario_text(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides, const std::string& base_dir) {
  Context ctx;
  ctx.file = name;
  ctx.base_dir = base_dir;
  YAML::Node root = detail::parse_yaml_text(text, name, "scenario");
  try {
    return read_tree(root, ctx, overrides);
  } catch (const YAML::Exception& e) {
    // Should not happen (every access is checked); never let it escape unexplained.
    throw ScenarioError(name, e.mark.is_null() ? 0 : e.mark.line + 1, 0, "", "", "", "YAML error: " + e.msg);
  }
}

std::uintmax_t max_input_bytes() {
  // Documented default 16 MiB; SNARC_MAX_INPUT_BYTES overrides it.
  return input_limit_from_env();
}

std::string detail::read_input_text(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ScenarioError(path, 0, 0, "", "", "", "is a folder, not a " + what + " file");
  // Only regular files: a FIFO would block, /dev/zero or /dev/urandom never end.
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw ScenarioError(path, 0, 0, "", "", "", "is not a regular file (a FIFO, device or socket); " + what +
                                                    " files are read from regular files only");
  const std::uintmax_t limit = max_input_bytes();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "", "", "cannot open the " + what + " file (no such file or not readable)");
  // Read at most limit + 1 bytes, so that a file that grows cannot exhaust memory.
  std::string buf(static_cast<std::size_t>(std::min<std::uintmax_t>(limit + 1, 1u << 20)), '\0');
  std::ostringstream text;
  std::uintmax_t total = 0;
  while (in && total <= limit) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    text.write(buf.data(), static_cast<std::streamsize>(n));
    total += n;
  }
  if (total > limit)
    throw ScenarioError(path, 0, 0, "", "", "", "is larger than the input limit of " + std::to_string(limit) +
                                                    " bytes; set SNARC_MAX_INPUT_BYTES to raise it");
  return text.str();
}

sim::Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string text = detail::read_input_text(path, "scenario");
  const fs::path dir = fs::absolute(fs::path(path), ec).parent_path();
  return load_scenario_text(text, path, overrides, dir.string());
}

}  // namespace snarc::io
