#include "diagrams/yaml/yaml_writer.h"

#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_node.h"

namespace iac {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

YamlNode Parse(const std::string& text) { return YamlNode(YamlNode::ParseText(text, "w"), "w"); }

const std::vector<double>& AwkwardDoubles() {
  static const std::vector<double> values = {0.1,
                                             1e-12,
                                             1.0 / 3.0,
                                             2.5e20,
                                             -0.0,
                                             std::numeric_limits<double>::denorm_min(),
                                             2.2250738585072009e-308,  // largest denormal
                                             std::numeric_limits<double>::min(),
                                             std::numeric_limits<double>::max(),
                                             -std::numeric_limits<double>::epsilon(),
                                             1e5,
                                             123456789.123456789,
                                             3.141592653589793};
  return values;
}

TEST(YamlWriterTest, DoublesReadBackBitIdentical) {
  const std::vector<double>& values = AwkwardDoubles();
  YamlWriter out;
  out.BeginMap();
  for (std::size_t i = 0; i < values.size(); ++i) out.Key("x" + std::to_string(i)).Value(values[i]);
  const Eigen::VectorXd vector = Eigen::Map<const Eigen::VectorXd>(values.data(), 3);
  Eigen::Matrix3d matrix;
  matrix << values[3], values[4], values[5], values[6], values[7], values[8], values[9], values[10],
      values[11];
  out.Key("vector").Vector(vector).Key("matrix").Matrix3(matrix).EndMap();
  const YamlNode root = Parse(out.Text());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double read = root.Required("x" + std::to_string(i)).Number();
    EXPECT_TRUE(SameBits(read, values[i])) << out.Text();
  }
  const Eigen::VectorXd vector_read = root.Required("vector").Vector(3);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(SameBits(vector_read(i), vector(i)));
  const Eigen::Matrix3d matrix_read = root.Required("matrix").Matrix3();
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(SameBits(matrix_read.data()[i], matrix.data()[i]));
}

TEST(YamlWriterTest, WritesBlockMapsInInsertionOrderAndShortVectorsInFlow) {
  YamlWriter out;
  out.BeginMap();
  out.Key("name").Value("fig2");
  out.Key("duration").Value(10.0);
  out.Key("steps").Value(100000);
  out.Key("adapt").Value(true);
  out.Key("controller").BeginMap();
  out.Key("law").Value(std::string("paper"));
  out.Key("kp").Vector(Eigen::Vector2d(4, 0.5));
  out.EndMap();
  out.Key("inertia").Matrix3(Eigen::Matrix3d::Identity());
  out.Key("payloads").BeginSequence();
  out.BeginMap().Key("mass").Value(3.0).EndMap();
  out.EndSequence();
  out.Key("a").Value(1e-3);
  out.EndMap();
  EXPECT_EQ(out.Text(),
            "name: fig2\n"
            "duration: 10\n"
            "steps: 100000\n"
            "adapt: true\n"
            "controller:\n"
            "  law: paper\n"
            "  kp: [4, 0.5]\n"
            "inertia:\n"
            "  - [1, 0, 0]\n"
            "  - [0, 1, 0]\n"
            "  - [0, 0, 1]\n"
            "payloads:\n"
            "  - mass: 3\n"
            "a: 0.001\n");
}

TEST(YamlWriterTest, LongVectorsAreWrittenOnePerLine) {
  YamlWriter out;
  out.BeginMap().Key("v").Vector(Eigen::VectorXd::Constant(8, 1.0 / 3.0)).EndMap();
  const std::string text = out.Text();
  EXPECT_EQ(text.find('['), std::string::npos) << text;
  EXPECT_EQ(Parse(text).Required("v").Vector(8), Eigen::VectorXd::Constant(8, 1.0 / 3.0));
}

TEST(YamlWriterTest, StringsThatLookLikeOtherValuesAreQuoted) {
  const std::vector<std::string> strings = {"true", "False", "1.5",   "-3",   ".inf",
                                            "~",    "null",  "",      "yes",  "a: b",
                                            "#x",   "x\ny",  " lead", "paper"};
  YamlWriter out;
  out.BeginMap();
  for (std::size_t i = 0; i < strings.size(); ++i)
    out.Key("s" + std::to_string(i)).Value(strings[i]);
  out.Key("true").Value("key quoted too").EndMap();
  const std::string text = out.Text();
  const YamlNode root = Parse(text);
  for (std::size_t i = 0; i < strings.size(); ++i) {
    const YamlNode value = root.Required("s" + std::to_string(i));
    EXPECT_EQ(value.String(), strings[i]) << text;
    EXPECT_EQ(value.yaml().Tag(), i + 1 == strings.size() ? "?" : "!") << strings[i];
  }
  EXPECT_NE(text.find("\"true\": key quoted too\n"), std::string::npos) << text;
}

TEST(YamlWriterTest, NonFiniteNumbersAreWrittenInYamlSpelling) {
  YamlWriter out;
  out.BeginSequence();
  out.Value(std::numeric_limits<double>::infinity());
  out.Value(-std::numeric_limits<double>::infinity());
  out.Value(std::numeric_limits<double>::quiet_NaN());
  out.EndSequence();
  EXPECT_EQ(out.Text(), "- .inf\n- -.inf\n- .nan\n");
  EXPECT_THROW(Parse(out.Text()).Item(0).Number(), InputError);  // input must be finite
}

TEST(YamlWriterTest, AnUnfinishedOrInvalidDocumentIsAProgrammingError) {
  YamlWriter open;
  open.BeginMap().Key("a").Value(1.0);
  EXPECT_THROW(open.Text(), std::logic_error);
  YamlWriter mismatched;
  mismatched.BeginMap().EndSequence();
  EXPECT_THROW(mismatched.Text(), std::logic_error);
}

}  // namespace
}  // namespace iac
