#pragma once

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
  /// {"k0", "adaptation.k0"}: a path that is an old key, or starts with one followed by `.`
  /// or `[`, is rewritten (`--set k0=100` sets adaptation.k0).
  explicit YamlOverrides(std::map<std::string, std::string> aliases = {});

  /// Adds `KEY.PATH=VALUE` (the argument of --set); throws InputError if the path or the
  /// value is malformed. Later overrides of the same path win.
  void Add(const std::string& assignment);

  /// Sets every override in `root`, in the order added: replaces existing values and creates
  /// missing (or empty) maps on the way. Throws InputError for an index past the end of a
  /// sequence or into something else, and for a key into a scalar or a sequence.
  void ApplyTo(YAML::Node& root) const;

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

  std::string Resolve(const std::string& path) const;
  static std::vector<Step> ParsePath(const std::string& path);
  static YAML::Node Descend(const YAML::Node& node, const Step& step, const std::string& parent,
                            const std::string& full_path);
  static YAML::Node Unmarked(const YAML::Node& node);

  std::map<std::string, std::string> aliases_;
  std::vector<Override> overrides_;
};

}  // namespace iac
