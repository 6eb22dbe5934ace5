#include "framework/primitives/integrator.h"

#include <gtest/gtest.h>

#include "framework/simulator.h"

namespace iac {
namespace {

TEST(IntegratorTest, IntegratesAConstantExactly) {
  Integrator integ("i", Eigen::Vector2d(1, 0));
  auto context = integ.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector2d(2, -3));
  Simulator sim(integ, std::move(context));
  sim.AdvanceTo(1.5);
  EXPECT_NEAR(sim.context().Eval(integ.output("y"))[0], 4.0, 1e-12);
  EXPECT_NEAR(sim.context().Eval(integ.output("y"))[1], -4.5, 1e-12);
  EXPECT_FALSE(integ.HasDirectFeedthrough(0, 0));
}

}  // namespace
}  // namespace iac
