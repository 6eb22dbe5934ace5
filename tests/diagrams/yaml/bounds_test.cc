#include "diagrams/yaml/bounds.h"

#include <limits>

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(BoundsTest, EachEndIsOpenClosedOrAbsent) {
  EXPECT_TRUE(Bounds().Contains(-1e300));
  EXPECT_FALSE(Bounds::Above(0).Contains(0));
  EXPECT_TRUE(Bounds::Above(0).Contains(1e-300));
  EXPECT_TRUE(Bounds::AtLeast(0).Contains(0));
  EXPECT_FALSE(Bounds::AtLeast(0).Contains(-1e-300));
  EXPECT_FALSE(Bounds::Below(1).Contains(1));
  EXPECT_TRUE(Bounds::AtMost(1).Contains(1));
  const Bounds unit = Bounds::AtLeast(0).AndBelow(1);
  EXPECT_TRUE(unit.Contains(0));
  EXPECT_FALSE(unit.Contains(1));
  EXPECT_FALSE(Bounds::Above(0).AndAtMost(2).Contains(2.5));
  EXPECT_FALSE(Bounds::AtLeast(0).Contains(std::numeric_limits<double>::quiet_NaN()));
}

TEST(BoundsTest, TextStatesTheBoundsWithShortestNumbers) {
  EXPECT_EQ(Bounds().Text(), "");
  EXPECT_EQ(Bounds::Above(0).Text(), "> 0");
  EXPECT_EQ(Bounds::AtLeast(0.1).Text(), ">= 0.1");
  EXPECT_EQ(Bounds::Below(1e-12).Text(), "< 1e-12");
  EXPECT_EQ(Bounds::AtMost(-2.5).Text(), "<= -2.5");
  EXPECT_EQ(Bounds::AtLeast(0).AndBelow(1).Text(), ">= 0 and < 1");
  EXPECT_EQ(Bounds::Above(0).AndAtMost(1.0 / 3.0).Text(), "> 0 and <= 0.3333333333333333");
}

}  // namespace
}  // namespace iac
