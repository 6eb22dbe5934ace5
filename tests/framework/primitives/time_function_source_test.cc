#include "framework/primitives/time_function_source.h"

#include <gtest/gtest.h>

#include "framework/simulator.h"

namespace iac {
namespace {

TEST(TimeFunctionSourceTest, EvaluatesAtTheContextTimeAndDeclaresBreakpoints) {
  TimeFunctionSource step(
      "step", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = t < 0.35 ? 0 : 1; }, {0.35});
  auto context = step.CreateDefaultContext();
  context->SetTime(0.2);
  EXPECT_EQ(context->Eval(step.output("y"))[0], 0.0);
  ASSERT_EQ(step.events().size(), 1u);
  EXPECT_EQ(step.events()[0].times, std::vector<double>{0.35});
  SimulatorConfig config;
  config.fixed_step = 0.1;
  Simulator sim(step, std::move(context), config);
  // Steps land on the breakpoint: 0.2 -> 0.3 -> 0.35 -> 0.45.
  sim.AdvanceTo(0.45);
  EXPECT_EQ(sim.statistics().steps_taken, 3);
}

}  // namespace
}  // namespace iac
