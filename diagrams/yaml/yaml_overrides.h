#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace iac {

/// `--set KEY.PATH=VALUE` overrides of a YAML tree, applied before the tree is read so that
/// an overridden value is checked exactly like a value from the file. A path is names
/// separated by `.` with `[i]` indices: `duration`, `gains.kp[1]`, `payloads[0].mass`. The
/// value is parsed as YAML: `100`, `paper`, `[1, 2, 3]`, `{mass: 3}`. Set values carry no
/// mark, so YamlNode reports mistakes in them as `--set payloads[0].mass: ...`; errors of the
/// override itself are InputErrors from "--set" naming the path.
class YamlOverrides {
 public:
  /// `aliases` maps old flat keys to their new paths, e.g. {"t_end", "duration"},
  /// {"k0", "adaptation.k0"}: a path that is an old key, alone or followed by `[`, is
  /// rewritten (`--set k0=100` sets adaptation.k0, `--set kp[1]=5` controller.gains.kp[1]);
  /// a longer path is not (`adaptation.k0` stays itself though `adaptation` is an alias).
  explicit YamlOverrides(std::map<std::string, std::string> aliases = {});

  /// Adds `KEY.PATH=VALUE` (the argument of --set); throws InputError if the path or the
  /// value is malformed. Later overrides of the same path win.
  void Add(const std::string& assignment);

  /// Sets every override in `root`, in the order added: replaces existing values and creates
  /// missing (or empty) maps on the way. An index into a sequence that `root` lacks starts
  /// from the sequence at the same path in `defaults` (the resolved tree, e.g. the default
  /// gains [4, 4] for `controller.gains.kp[1]=5`), if there is one. Throws InputError for an
  /// index past the end of a sequence or into something else, and for a key into a scalar or
  /// a sequence.
  void ApplyTo(YAML::Node& root,
               const YAML::Node& defaults = YAML::Node(YAML::NodeType::Undefined)) const;
  /// The same, with the resolved tree made by `defaults` only if an override needs it (an
  /// index into a sequence `root` lacks), and then once.
  void ApplyTo(YAML::Node& root, const std::function<YAML::Node()>& defaults) const;

  bool empty() const { return overrides_.empty(); }

  /// `path` with an old flat key replaced by its key path (`k0` -> `adaptation.k0`, `kp[1]`
  /// -> `controller.gains.kp[1]`); any other path as given.
  std::string Resolve(const std::string& path) const;

  /// The node at `path` in `root` (aliases resolved, e.g. "k0" -> adaptation.k0), or an
  /// undefined node if there is none. Throws InputError if the path is malformed.
  YAML::Node Find(const YAML::Node& root, const std::string& path) const;

 private:
  struct Step {
    std::string key;   // a map key, or empty for an index
    int index = -1;    // a sequence index, or -1 for a key
    std::string path;  // the path up to and including this step
  };
  struct Override {
    std::string path;
    std::vector<Step> steps;
    YAML::Node value;
  };

  static std::vector<Step> ParsePath(const std::string& path);
  static YAML::Node Descend(const YAML::Node& node, const Step& step, const std::string& parent,
                            const std::string& full_path);
  static YAML::Node Lookup(const YAML::Node& node, const Step& step);
  static YAML::Node Unmarked(const YAML::Node& node);

  std::map<std::string, std::string> aliases_;
  std::vector<Override> overrides_;
};

}  // namespace iac
