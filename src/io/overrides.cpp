// --set key.path=value: walk (and where needed create) the YAML tree along the path and put
// the value there, parsed as YAML. Unknown keys are left for the loader to report.
#include <cctype>
#include <string>
#include <vector>

#include "snarc/io/scenario_io.hpp"
#include "yaml_reader.hpp"

namespace snarc::io {

namespace detail {

namespace {

// One step of a path: a key, or an index / controller name in brackets.
struct Step {
  bool is_index = false;
  std::string key;  ///< key, or the bracket text
};

[[noreturn]] void bad(const std::string& text, const std::string& field, const std::string& found,
                      const std::string& allowed) {
  throw ScenarioError("--set " + text, 0, 0, field, found, allowed);
}

// "a.b[0].c" -> steps; keys are letters, digits and '_'.
std::vector<Step> parse_path(const std::string& text, const std::string& path) {
  const std::string form = "a path like timing.duration or controllers[0].kd (or controllers[eq29].kd)";
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) bad(text, path, "'" + path + "'", form);
      steps.push_back({true, path.substr(i + 1, close - i - 1)});
      i = close + 1;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) bad(text, path, "'" + path + "'", form);
      }
      continue;
    }
    std::size_t j = i;
    while (j < path.size() && (std::isalnum(static_cast<unsigned char>(path[j])) || path[j] == '_')) ++j;
    if (j == i) bad(text, path, "'" + path + "'", form);
    steps.push_back({false, path.substr(i, j - i)});
    i = j;
    if (i < path.size() && path[i] == '.') {
      ++i;
      if (i == path.size()) bad(text, path, "'" + path + "'", form);
    } else if (i < path.size() && path[i] != '[') {
      bad(text, path, "'" + path + "'", form);
    }
  }
  if (steps.empty() || steps[0].is_index) bad(text, path, "'" + path + "'", form);
  return steps;
}

// What a node is, for messages.
std::string kind_of(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a sequence of " + std::to_string(n.size()) + " items";
  if (n.IsScalar()) return "the value " + n.Scalar();
  return "nothing";
}

}  // namespace

std::string apply_override_path(YAML::Node& root, const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) bad(text, "", "'" + text + "'", "key.path=value");
  const std::string path = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);
  const std::vector<Step> steps = parse_path(text, path);

  // The value, parsed as YAML (a scalar or a flow collection).
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    bad(text, path, "'" + value_text + "' (" + e.msg + ")", "a YAML scalar or flow collection, e.g. 20 or [0.1, 0.2]");
  }

  // Walk to the parent of the last step, creating mappings for missing keys.
  YAML::Node cur;
  cur.reset(root);
  std::string done;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& st = steps[k];
    const bool last = k + 1 == steps.size();
    if (!st.is_index) {
      if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);
      if (!cur.IsMap())
        bad(text, done, kind_of(cur), "a mapping to set the key '" + st.key + "' in");
      done = child_path(done, st.key);
      if (last) {
        cur[st.key] = value;
        return done;
      }
      if (!cur[st.key]) cur[st.key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[st.key];
      cur.reset(next);
      continue;
    }
    // [i] or [name]: an existing element of a sequence.
    if (!cur.IsSequence()) bad(text, done, kind_of(cur), "a sequence to index with [" + st.key + "]");
    std::size_t idx = cur.size();
    const bool digits = st.key.find_first_not_of("0123456789") == std::string::npos;
    if (digits) {
      idx = st.key.size() > 6 ? cur.size() : static_cast<std::size_t>(std::stoul(st.key));
      if (idx >= cur.size())
        bad(text, done + "[" + st.key + "]", "index " + st.key,
            "an index below " + std::to_string(cur.size()) + " (the number of entries)");
    } else {
      std::vector<std::string> names;
      for (std::size_t i = 0; i < cur.size(); ++i) {
        const YAML::Node e = cur[i];
        if (e.IsMap() && e["name"] && e["name"].IsScalar()) {
          names.push_back(e["name"].Scalar());
          if (e["name"].Scalar() == st.key && idx == cur.size()) idx = i;
        }
      }
      if (idx == cur.size())
        bad(text, done + "[" + st.key + "]", "no entry named '" + st.key + "'",
            names.empty() ? std::string("an index") : "an index or one of the names " + one_of(names));
    }
    done += '[';
    done += std::to_string(idx);
    done += ']';
    if (last) {
      cur[idx] = value;
      return done;
    }
    YAML::Node next = cur[idx];
    cur.reset(next);
  }
  return done;
}

}  // namespace detail

void apply_override(YAML::Node& root, const std::string& text) { (void)detail::apply_override_path(root, text); }

}  // namespace snarc::io
