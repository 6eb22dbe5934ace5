#include "framework/primitives/pass_through.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(PassThroughTest, CopiesItsInput) {
  PassThrough p("p", 3);
  auto context = p.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(context->Eval(p.output("y")), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(p.HasDirectFeedthrough(0, 0));
}

}  // namespace
}  // namespace iac
