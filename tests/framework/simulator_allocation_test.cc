// Proves that a simulation step allocates nothing on the heap once initialized: global
// operator new is replaced by a counting one for this test executable.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/adder.h"
#include "framework/primitives/gain.h"
#include "framework/primitives/integrator.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/simulator.h"
#include "tests/framework/test_blocks.h"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = allocations.load();
  const SimulationResult result = sim.AdvanceTo(1.0);
  const long during = allocations.load() - before;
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
  const long before = allocations.load();
  auto p = std::make_unique<int>(3);
  EXPECT_EQ(allocations.load() - before, 1);
}

}  // namespace
}  // namespace iac
