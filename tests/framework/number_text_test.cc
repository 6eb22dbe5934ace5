#include "framework/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace iac {
namespace {

TEST(NumberTextTest, ShortestTextThatReadsBackExactly) {
  EXPECT_EQ(NumberText(1e-12), "1e-12");
  EXPECT_EQ(NumberText(0.1), "0.1");
  EXPECT_EQ(NumberText(1e-6), "1e-06");
  EXPECT_EQ(NumberText(8.982), "8.982");
  EXPECT_EQ(NumberText(-0.0), "-0");
  EXPECT_EQ(NumberText(3.0), "3");
  EXPECT_EQ(NumberText(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(NumberText(std::nan("")), "nan");
  for (double v : {1.0 / 3.0, 2.5e20, 4.9406564584124654e-324, 0.1 + 0.2, M_PI}) {
    EXPECT_EQ(std::strtod(NumberText(v).c_str(), nullptr), v) << NumberText(v);
  }
  std::string out = "x=";
  AppendNumber(out, 0.25);
  EXPECT_EQ(out, "x=0.25");
}

}  // namespace
}  // namespace iac
