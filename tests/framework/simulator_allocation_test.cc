// Proves that a simulation step allocates nothing on the heap once initialized: global
// operator new is replaced by the counting one of tests/allocation_counter.h (this is the
// one file of framework_tests that includes it).

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "framework/csv_log_writer.h"
#include "framework/diagram_builder.h"
#include "framework/log_observer_thread.h"
#include "framework/primitives/adder.h"
#include "framework/primitives/gain.h"
#include "framework/primitives/integrator.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/signal_logger.h"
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

/// Counts the rows the LogObserverThread has given (read from the simulation's thread).
struct RowsGiven : LogObserver {
  void OnRow(double, const Eigen::Ref<const Eigen::VectorXd>&) override { ++rows; }
  /// Waits until `count` rows have been given.
  void WaitFor(long count) const {
    while (rows.load() < count) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::atomic<long> rows{0};
};

TEST(SimulatorAllocationTest, LoggingToACsvFileDoesNotAllocate) {
  DiagramBuilder builder("logged");
  auto& osc = builder.Add<testing::HarmonicOscillator>("osc", 3.0, 1.0, 0.0);
  auto& logger = builder.Add<SignalLogger>("log", std::vector<std::string>{"x", "v"}, 1e-3);
  builder.Connect(osc.output("x"), logger.input("u"));
  auto diagram = builder.Build();
  const std::string path =
      ::testing::TempDir() + "/allocation_" + std::to_string(getpid()) + ".csv";
  CsvLogWriter csv(path, logger.column_names(), 4096);  // about ten writes a second
  RowsGiven given;
  LogObserverThread thread(2, {&csv, &given});  // as RunExperiment logs
  SimulatorConfig config;
  config.fixed_step = 2.5e-4;
  Simulator sim(*diagram, nullptr, config);
  logger.AddObserver(sim.mutable_context(), thread);
  // Batches of 10922 rows. The thread's first batch is done before the count starts (a new
  // thread's first steps may allocate, e.g. its dynamic TLS) and the count ends before the
  // thread does: the count covers 40000 rows logged and three batches formatted and written.
  const long batch = 10922;
  ASSERT_TRUE(sim.AdvanceTo(12.0).reached_end());  // 12001 rows
  given.WaitFor(batch);
  const long before = testing::allocation_count().load();
  ASSERT_TRUE(sim.AdvanceTo(52.0).reached_end());  // 52001 rows: 4 full batches
  given.WaitFor(4 * batch);
  EXPECT_EQ(testing::allocation_count().load() - before, 0) << "heap allocations in 40000 rows";
  thread.Finish();
  csv.Commit();
  EXPECT_GT(std::filesystem::file_size(path), 52001u * 10u);
  std::filesystem::remove(path);
}

TEST(SimulatorAllocationTest, TheCounterSeesAllocations) {
  const long before = testing::allocation_count().load();
  auto p = std::make_unique<int>(3);
  asm volatile("" : : "r"(p.get()) : "memory");  // the int escapes: clang may not elide it
  EXPECT_EQ(testing::allocation_count().load() - before, 1);
  Eigen::VectorXd v(100);  // Eigen allocates with malloc, not operator new
  v.setZero();
  asm volatile("" : : "r"(v.data()) : "memory");
  EXPECT_EQ(testing::allocation_count().load() - before, 2);
}

}  // namespace
}  // namespace iac
