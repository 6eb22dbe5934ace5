#include "framework/primitives/zero_order_hold.h"

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/time_function_source.h"
#include "framework/simulator.h"

namespace iac {
namespace {

TEST(ZeroOrderHoldTest, HoldsTheSampleTakenAtEachPeriod) {
  DiagramBuilder builder("d");
  auto& ramp = builder.Add<TimeFunctionSource>(
      "ramp", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = t; });
  auto& hold = builder.Add<ZeroOrderHold>("hold", 0.2, Eigen::VectorXd::Constant(1, -1.0), 0.1);
  builder.Connect(ramp.output("y"), hold.input("u"));
  auto diagram = builder.Build();
  Simulator sim(*diagram);
  sim.AdvanceTo(0.05);
  EXPECT_EQ(sim.context().Eval(hold.output("y"))[0], -1.0);  // before the first sample
  sim.AdvanceTo(0.29);
  EXPECT_NEAR(sim.context().Eval(hold.output("y"))[0], 0.1, 1e-15);
  // The second sample is at 0.1 + 1 * 0.2 = 0.30000000000000004 (computed exactly as
  // offset + k * period): advancing to 0.3 stops just before it.
  sim.AdvanceTo(0.3);
  EXPECT_NEAR(sim.context().Eval(hold.output("y"))[0], 0.1, 1e-15);
  sim.AdvanceTo(0.31);
  EXPECT_EQ(sim.context().Eval(hold.output("y"))[0], 0.1 + 0.2);
  EXPECT_FALSE(hold.HasDirectFeedthrough(0, 0));
}

TEST(ZeroOrderHoldTest, RejectsANonPositivePeriod) {
  EXPECT_THROW(ZeroOrderHold("h", 0.0, Eigen::VectorXd::Zero(1)), std::invalid_argument);
}

}  // namespace
}  // namespace iac
