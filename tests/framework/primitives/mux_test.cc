#include "framework/primitives/mux.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(MuxTest, Concatenates) {
  Mux mux("m", {1, 2});
  auto context = mux.CreateDefaultContext();
  context->FixInput(0, Eigen::VectorXd::Constant(1, 7.0));
  context->FixInput(1, Eigen::Vector2d(8, 9));
  EXPECT_EQ(context->Eval(mux.output("y")), Eigen::Vector3d(7, 8, 9));
}

}  // namespace
}  // namespace iac
