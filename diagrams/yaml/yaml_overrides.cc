#include "diagrams/yaml/yaml_overrides.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <utility>

#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_node.h"

namespace iac {
namespace {

constexpr const char* kSource = YamlNode::kUnpositionedSource;

std::string Trimmed(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

/// How a message names the node at `path`.
std::string Name(const std::string& path) {
  return path.empty() ? "the document" : "'" + path + "'";
}

std::string Kind(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  return "a scalar ('" + node.Scalar() + "')";
}

}  // namespace

YamlOverrides::YamlOverrides(std::map<std::string, std::string> aliases)
    : aliases_(std::move(aliases)) {}

void YamlOverrides::Add(const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) {
    throw InputError(kSource, 0, 0, "", "expected KEY.PATH=VALUE, got '" + assignment + "'");
  }
  Override entry;
  entry.path = Resolve(Trimmed(assignment.substr(0, equals)));
  entry.steps = ParsePath(entry.path);
  const std::string text = assignment.substr(equals + 1);
  if (Trimmed(text).empty()) {
    throw InputError(kSource, 0, 0, entry.path,
                     "expected a value after '=' (write \"\" for an empty string)");
  }
  try {
    const std::string value = Trimmed(text);
    entry.value = value == "~" || value == "null" ? YAML::Node(YAML::NodeType::Null)
                                                  : YamlNode::ParseText(text, kSource);
  } catch (const InputError& e) {
    throw InputError(kSource, 0, 0, entry.path, "invalid value '" + text + "': " + e.message());
  }
  overrides_.push_back(std::move(entry));
}

/// The path with its longest matching alias replaced: an old key alone or indexed.
std::string YamlOverrides::Resolve(const std::string& path) const {
  const std::pair<const std::string, std::string>* best = nullptr;
  for (const auto& alias : aliases_) {
    const std::string& old_key = alias.first;
    const bool prefix = path.compare(0, old_key.size(), old_key) == 0;
    const char next = path.size() > old_key.size() ? path[old_key.size()] : '[';
    if (prefix && next == '[' && (!best || old_key.size() > best->first.size())) {
      best = &alias;
    }
  }
  return best ? best->second + path.substr(best->first.size()) : path;
}

std::vector<YamlOverrides::Step> YamlOverrides::ParsePath(const std::string& path) {
  const InputError malformed(kSource, 0, 0, "",
                             "expected a key path like gains.kp[1] before '=', got '" + path + "'");
  std::vector<Step> steps;
  std::string prefix;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (steps.empty() || close == std::string::npos) throw malformed;
      int index = -1;
      const char* end = path.data() + close;
      if (std::from_chars(path.data() + i + 1, end, index).ptr != end || index < 0) {
        throw malformed;
      }
      prefix += path.substr(i, close - i + 1);
      steps.push_back({"", index, prefix});
      i = close + 1;
      continue;
    }
    if (!steps.empty() && path[i++] != '.') throw malformed;
    const std::size_t end = std::min(path.find_first_of(".[]", i), path.size());
    const std::string key = path.substr(i, end - i);
    if (key.empty()) throw malformed;
    prefix = prefix.empty() ? key : prefix + '.' + key;
    steps.push_back({key, -1, prefix});
    i = end;
  }
  if (steps.empty()) throw malformed;
  return steps;
}

void YamlOverrides::ApplyTo(YAML::Node& root, const YAML::Node& defaults) const {
  ApplyTo(root, [&defaults] { return defaults; });
}

void YamlOverrides::ApplyTo(YAML::Node& root,
                            const std::function<YAML::Node()>& defaults) const {
  if (!overrides_.empty() && root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  std::optional<YAML::Node> resolved;  // made at the first index into a missing sequence
  for (const Override& entry : overrides_) {
    YAML::Node node = root;
    std::string parent;
    for (std::size_t k = 0; k < entry.steps.size(); ++k) {
      const Step& step = entry.steps[k];
      if (step.index >= 0 && (!node.IsDefined() || node.IsNull())) {
        if (!resolved) resolved = defaults();
        YAML::Node fallback = *resolved;
        for (std::size_t j = 0; j < k; ++j) fallback.reset(Lookup(fallback, entry.steps[j]));
        if (fallback.IsSequence()) node = Unmarked(fallback);  // the tree now holds the default
      }
      node.reset(Descend(node, step, parent, entry.path));  // reset rebinds; = would assign
      parent = step.path;
    }
    node = Unmarked(entry.value);  // assigns in place, so the tree holds the value
  }
}

YAML::Node YamlOverrides::Find(const YAML::Node& root, const std::string& path) const {
  YAML::Node node = root;
  for (const Step& step : ParsePath(Resolve(Trimmed(path)))) node.reset(Lookup(node, step));
  return node;
}

/// The child `step` names, or an undefined node; never inserts.
YAML::Node YamlOverrides::Lookup(const YAML::Node& node, const Step& step) {
  const bool in_map = step.index < 0 && node.IsMap() && node[step.key].IsDefined();
  const bool in_sequence =
      step.index >= 0 && node.IsSequence() && step.index < static_cast<int>(node.size());
  if (!in_map && !in_sequence) return YAML::Node(YAML::NodeType::Undefined);
  return in_map ? node[step.key] : node[step.index];
}

/// The child of `node` that `step` names; a missing or empty map on the way is created.
YAML::Node YamlOverrides::Descend(const YAML::Node& node, const Step& step,
                                  const std::string& parent, const std::string& full_path) {
  YAML::Node target = node;
  if (step.index < 0) {
    if (!target.IsDefined() || target.IsNull()) target = YAML::Node(YAML::NodeType::Map);
    if (!target.IsMap()) {
      throw InputError(
          kSource, 0, 0, full_path,
          Name(parent) + " is " + Kind(target) + ", so it has no key '" + step.key + "'");
    }
    return target[step.key];
  }
  if (!target.IsDefined() || target.IsNull()) {
    throw InputError(
        kSource, 0, 0, full_path,
        Name(parent) + " does not exist, so it has no item [" + std::to_string(step.index) + "]");
  }
  if (!target.IsSequence()) {
    throw InputError(kSource, 0, 0, full_path,
                     Name(parent) + " is " + Kind(target) + ", so it has no item [" +
                         std::to_string(step.index) + "]");
  }
  if (step.index >= static_cast<int>(target.size())) {
    throw InputError(kSource, 0, 0, full_path,
                     "index " + std::to_string(step.index) + " is past the end of " + Name(parent) +
                         " (" + std::to_string(target.size()) + " items)");
  }
  return target[step.index];
}

/// A deep copy of `node` made of new nodes, which have no mark.
YAML::Node YamlOverrides::Unmarked(const YAML::Node& node) {
  if (node.IsScalar()) {
    YAML::Node copy(node.Scalar());
    copy.SetTag(node.Tag());
    return copy;
  }
  if (node.IsSequence()) {
    YAML::Node copy(YAML::NodeType::Sequence);
    for (const YAML::Node& item : node) copy.push_back(Unmarked(item));
    return copy;
  }
  if (node.IsMap()) {
    YAML::Node copy(YAML::NodeType::Map);
    for (auto it = node.begin(); it != node.end(); ++it) {
      copy.force_insert(Unmarked(it->first), Unmarked(it->second));
    }
    return copy;
  }
  return YAML::Node(YAML::NodeType::Null);
}

}  // namespace iac
