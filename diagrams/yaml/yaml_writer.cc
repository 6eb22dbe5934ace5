#include "diagrams/yaml/yaml_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "framework/number_text.h"

namespace iac {
namespace {

/// Longer numeric vectors are written one number per line.
constexpr std::size_t kMaxFlowWidth = 60;

/// NumberText for finite values; YAML's own spelling for the others.
std::string NumberLiteral(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return NumberText(value);
}

/// Whether `text`, written plain, would read back as something other than this string (a
/// number, a bool, null, or nothing); the emitter itself quotes `a: b`, `#x` and the like.
bool NeedsQuotes(const std::string& text) {
  if (text.empty()) return true;
  const unsigned char first = static_cast<unsigned char>(text[0]);
  if (!std::isalpha(first) && first != '_') return true;
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::vector<std::string> kWords = {"true", "false", "yes", "no",  "on",
                                                  "off",  "y",     "n",   "null"};
  return std::find(kWords.begin(), kWords.end(), lower) != kWords.end();
}

}  // namespace

YamlWriter::YamlWriter() {
  emitter_.SetIndent(2);
  emitter_.SetMapFormat(YAML::Block);
  emitter_.SetSeqFormat(YAML::Block);
}

YamlWriter& YamlWriter::BeginMap() {
  emitter_ << YAML::BeginMap;
  ++depth_;
  return *this;
}

YamlWriter& YamlWriter::EndMap() {
  emitter_ << YAML::EndMap;
  --depth_;
  return *this;
}

YamlWriter& YamlWriter::BeginSequence() {
  emitter_ << YAML::BeginSeq;
  ++depth_;
  return *this;
}

YamlWriter& YamlWriter::EndSequence() {
  emitter_ << YAML::EndSeq;
  --depth_;
  return *this;
}

YamlWriter& YamlWriter::Key(const std::string& key) {
  emitter_ << YAML::Key;
  Value(key);
  emitter_ << YAML::Value;
  return *this;
}

YamlWriter& YamlWriter::Value(double value) {
  emitter_ << NumberLiteral(value);
  return *this;
}

YamlWriter& YamlWriter::Value(int value) {
  emitter_ << value;
  return *this;
}

YamlWriter& YamlWriter::Value(bool value) {
  emitter_ << value;
  return *this;
}

YamlWriter& YamlWriter::Value(const std::string& value) {
  if (NeedsQuotes(value)) emitter_ << YAML::DoubleQuoted;
  emitter_ << value;
  return *this;
}

YamlWriter& YamlWriter::Value(const char* value) { return Value(std::string(value)); }

YamlWriter& YamlWriter::Vector(const Eigen::VectorXd& values) {
  std::size_t width = 2;
  for (const double value : values) width += NumberLiteral(value).size() + 2;
  NumberSequence(values, width <= kMaxFlowWidth);
  return *this;
}

YamlWriter& YamlWriter::Matrix3(const Eigen::Matrix3d& matrix) {
  emitter_ << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) NumberSequence(matrix.row(i).transpose(), true);
  emitter_ << YAML::EndSeq;
  return *this;
}

void YamlWriter::NumberSequence(const Eigen::Ref<const Eigen::VectorXd>& values, bool flow) {
  if (flow) emitter_ << YAML::Flow;
  emitter_ << YAML::BeginSeq;
  for (const double value : values) emitter_ << NumberLiteral(value);
  emitter_ << YAML::EndSeq;
}

std::string YamlWriter::Text() const {
  if (depth_ != 0) {
    throw std::logic_error("YamlWriter: " + std::to_string(depth_) +
                           " maps or sequences are still open");
  }
  if (!emitter_.good()) throw std::logic_error("YamlWriter: " + emitter_.GetLastError());
  return std::string(emitter_.c_str()) + '\n';
}

}  // namespace iac
