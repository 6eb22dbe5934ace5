#include "framework/primitives/gain.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(GainTest, MultipliesByTheMatrix) {
  Eigen::MatrixXd K(2, 3);
  K << 1, 2, 3, 4, 5, 6;
  Gain gain("k", K);
  EXPECT_EQ(gain.input("u").size(), 3);
  EXPECT_EQ(gain.output("y").size(), 2);
  auto context = gain.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector3d(1, -1, 2));
  EXPECT_EQ(context->Eval(gain.output("y")), Eigen::Vector2d(5, 11));
  EXPECT_TRUE(gain.HasDirectFeedthrough(0, 0));
}

}  // namespace
}  // namespace iac
