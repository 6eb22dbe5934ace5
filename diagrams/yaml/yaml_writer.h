#pragma once

#include <string>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace iac {

/// Writes YAML that YamlNode reads back exactly (for `iac show`): maps in the order their
/// keys are written, sequences, strings, bools, integers, and doubles as NumberText, so that
/// every double reads back bit-identical. Maps and sequences are block style; numeric
/// vectors that fit on a short line are flow style (`kp: [4, 4]`), and so are matrix rows.
///
///   YamlWriter out;
///   out.BeginMap();
///   out.Key("duration").Value(10.0);
///   out.Key("gains").BeginMap();
///   out.Key("kp").Vector(Eigen::Vector2d(4, 4));
///   out.EndMap();
///   out.EndMap();
///   std::cout << out.Text();
class YamlWriter {
 public:
  YamlWriter();

  /// Starts a map, as the document, a value or a sequence item; EndMap() closes it.
  YamlWriter& BeginMap();
  YamlWriter& EndMap();
  /// Starts a block sequence; EndSequence() closes it.
  YamlWriter& BeginSequence();
  YamlWriter& EndSequence();
  /// The next key of the current map; its value follows.
  YamlWriter& Key(const std::string& key);

  /// A value (after Key) or a sequence item. Strings that would read back as something
  /// else (`true`, `1.5`, `~`, ``) are quoted; non-finite doubles are .inf, -.inf, .nan.
  YamlWriter& Value(double value);
  YamlWriter& Value(int value);
  YamlWriter& Value(bool value);
  YamlWriter& Value(const std::string& value);
  YamlWriter& Value(const char* value);
  /// A sequence of numbers (what YamlNode::Vector reads): flow style if it fits on a short
  /// line, else one number per line.
  YamlWriter& Vector(const Eigen::VectorXd& values);
  /// Three rows, each a flow sequence of three numbers (what YamlNode::Matrix3 reads).
  YamlWriter& Matrix3(const Eigen::Matrix3d& matrix);

  /// The document, ending in a newline. Throws std::logic_error if a map or sequence is
  /// still open or the calls did not form a document (e.g. Value without Key in a map).
  std::string Text() const;

 private:
  void NumberSequence(const Eigen::Ref<const Eigen::VectorXd>& values, bool flow);

  YAML::Emitter emitter_;
  int depth_ = 0;  // open maps and sequences
};

}  // namespace iac
