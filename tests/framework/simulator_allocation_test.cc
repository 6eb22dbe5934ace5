// Proves that a simulation step allocates nothing on the heap once initialized: global
// operator new is replaced by the counting one of tests/allocation_counter.h (this is the
// one file of framework_tests that includes it).

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/adder.h"
#include "framework/primitives/gain.h"
#include "framework/primitives/integrator.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/simulator.h"
#include "tests/allocation_counter.h"
#include "tests/framework/test_blocks.h"

namespace iac {
namespace {

/// A sampled feedback loop: oscillator -> hold (periodic) -> gain -> integrator.
std::unique_ptr<Diagram> SampledLoop() {
  DiagramBuilder builder("loop");
  auto& osc = builder.Add<testing::HarmonicOscillator>("osc", 3.0, 1.0, 0.0);
  auto& hold = builder.Add<ZeroOrderHold>("hold", 1e-3, Eigen::Vector2d::Zero());
  auto& gain = builder.Add<Gain>("k", Eigen::MatrixXd::Identity(2, 2) * 0.5);
  auto& sum = builder.Add<Adder>("sum", 2, 2);
  auto& integ = builder.Add<Integrator>("i", Eigen::Vector2d::Zero());
  builder.Connect(osc.output("x"), hold.input("u"));
  builder.Connect(hold.output("y"), gain.input("u"));
  builder.Connect(gain.output("y"), sum.input("u0"));
  builder.Connect(integ.output("y"), sum.input("u1"));
  builder.Connect(sum.output("y"), integ.input("u"));
  return builder.Build();
}

void ExpectNoAllocationPerStep(IntegrationScheme scheme) {
  auto diagram = SampledLoop();
  SimulatorConfig config;
  config.integrator = scheme;
  config.fixed_step = 2.5e-4;
  Simulator sim(*diagram, nullptr, config);
  ASSERT_TRUE(sim.AdvanceTo(0.01).reached_end());  // initialization may allocate
  const auto steps_before = sim.statistics().steps_taken;
  const long before = testing::allocation_count().load();
  const SimulationResult result = sim.AdvanceTo(1.0);
  const long during = testing::allocation_count().load() - before;
  ASSERT_TRUE(result.reached_end());
  EXPECT_GE(sim.statistics().steps_taken - steps_before, 990);  // at least one per sample
  EXPECT_EQ(during, 0) << "heap allocations during " << sim.statistics().steps_taken - steps_before
                       << " steps";
}

TEST(SimulatorAllocationTest, Rk4StepsDoNotAllocate) {
  ExpectNoAllocationPerStep(IntegrationScheme::kRungeKutta4);
}

TEST(SimulatorAllocationTest, AdaptiveStepsDoNotAllocate) {
  ExpectNoAllocationPerStep(IntegrationScheme::kDormandPrince54);
}

TEST(SimulatorAllocationTest, TheCounterSeesAllocations) {
  const long before = testing::allocation_count().load();
  auto p = std::make_unique<int>(3);
  EXPECT_EQ(testing::allocation_count().load() - before, 1);
  Eigen::VectorXd v(100);  // Eigen allocates with malloc, not operator new
  v.setZero();
  EXPECT_EQ(testing::allocation_count().load() - before, 2);
}

}  // namespace
}  // namespace iac
