#include "framework/primitives/constant.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(ConstantTest, OutputsItsParameter) {
  Constant c("c", Eigen::Vector2d(1, 2));
  auto context = c.CreateDefaultContext();
  EXPECT_EQ(context->Eval(c.output("y")), Eigen::Vector2d(1, 2));
  context->SetParameter(c, "value", Eigen::Vector2d(3, 4));
  EXPECT_EQ(context->Eval(c.output("y")), Eigen::Vector2d(3, 4));
  EXPECT_FALSE(c.HasDirectFeedthrough(0, 0));
}

}  // namespace
}  // namespace iac
