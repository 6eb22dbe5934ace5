#include "framework/primitives/demux.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(DemuxTest, Splits) {
  Demux demux("d", {2, 1});
  auto context = demux.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(context->Eval(demux.output("y0")), Eigen::Vector2d(7, 8));
  EXPECT_EQ(context->Eval(demux.output("y1"))[0], 9.0);
}

}  // namespace
}  // namespace iac
