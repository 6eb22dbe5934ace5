#include "framework/primitives/adder.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(AdderTest, SignedSum) {
  Adder error("e", 2, {+1.0, -1.0});
  auto context = error.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector2d(5, 1));
  context->FixInput(1, Eigen::Vector2d(2, 3));
  EXPECT_EQ(context->Eval(error.output("y")), Eigen::Vector2d(3, -2));
}

TEST(AdderTest, RejectsSignsOtherThanPlusOrMinusOne) {
  EXPECT_THROW(Adder("e", 1, {1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(Adder("e", 1, std::vector<double>{}), std::invalid_argument);
}

}  // namespace
}  // namespace iac
