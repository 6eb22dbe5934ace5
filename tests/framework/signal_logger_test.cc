#include "framework/signal_logger.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/time_function_source.h"
#include "framework/simulator.h"

namespace iac {
namespace {

/// Keeps every row it is given, and its own name in `calls` at each row.
class Recorder : public LogObserver {
 public:
  explicit Recorder(std::string name = "", std::vector<std::string>* calls = nullptr)
      : name_(std::move(name)), calls_(calls) {}
  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override {
    times.push_back(t);
    rows.emplace_back(values);
    if (calls_ != nullptr) calls_->push_back(name_);
  }
  std::vector<double> times;
  std::vector<Eigen::VectorXd> rows;

 private:
  std::string name_;
  std::vector<std::string>* calls_;
};

/// ramp -> log: the ramp's output is [t, 2 t]; `evaluations` counts its calls.
std::unique_ptr<Diagram> RampWithLogger(double period, SignalLogger** logger,
                                        int* evaluations = nullptr) {
  DiagramBuilder builder("logged");
  auto& ramp = builder.Add<TimeFunctionSource>(
      "ramp", 2, [evaluations](double t, Eigen::Ref<Eigen::VectorXd> y) {
        if (evaluations != nullptr) ++*evaluations;
        y << t, 2.0 * t;
      });
  *logger = &builder.Add<SignalLogger>("log", std::vector<std::string>{"a", "b"}, period);
  builder.Connect(ramp.output("y"), (*logger)->input("u"));
  return builder.Build();
}

TEST(SignalLoggerTest, PeriodicLogRecordsEachSampleTime) {
  SignalLogger* logger;
  auto diagram = RampWithLogger(0.25, &logger);
  Simulator sim(*diagram);
  Recorder recorder;
  logger->AddObserver(sim.mutable_context(), recorder);
  sim.AdvanceTo(1.0);
  ASSERT_EQ(recorder.times.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(recorder.times[k], 0.25 * k);
    EXPECT_EQ(recorder.rows[k], Eigen::Vector2d(0.25 * k, 0.5 * k));
  }
}

TEST(SignalLoggerTest, PerStepLogRecordsTheInitialTimeAndEveryStep) {
  SignalLogger* logger;
  auto diagram = RampWithLogger(0.0, &logger);
  SimulatorConfig config;
  config.fixed_step = 0.1;
  Simulator sim(*diagram, nullptr, config);
  Recorder recorder;
  logger->AddObserver(sim.mutable_context(), recorder);
  sim.AdvanceTo(1.0);
  EXPECT_EQ(static_cast<long long>(recorder.times.size()), sim.statistics().steps_taken + 1);
  EXPECT_EQ(recorder.times.front(), 0.0);
  EXPECT_EQ(recorder.times.back(), 1.0);
}

TEST(SignalLoggerTest, EveryObserverSeesEveryRowInTheOrderAdded) {
  SignalLogger* logger;
  auto diagram = RampWithLogger(0.1, &logger);
  Simulator sim(*diagram);
  std::vector<std::string> calls;
  Recorder first("first", &calls), second("second", &calls);
  logger->AddObserver(sim.mutable_context(), first);
  logger->AddObserver(sim.mutable_context(), second);
  sim.AdvanceTo(1.0);
  ASSERT_EQ(first.times.size(), 11u);
  EXPECT_EQ(first.times, second.times);
  EXPECT_EQ(first.rows, second.rows);
  for (size_t k = 0; k < calls.size(); ++k) EXPECT_EQ(calls[k], k % 2 == 0 ? "first" : "second");
}

TEST(SignalLoggerTest, ObserversBelongToOneContext) {
  SignalLogger* logger;
  auto diagram = RampWithLogger(0.5, &logger);
  Simulator a(*diagram), b(*diagram);
  Recorder recorder;
  logger->AddObserver(a.mutable_context(), recorder);
  a.AdvanceTo(1.0);
  b.AdvanceTo(1.0);
  EXPECT_EQ(recorder.times, (std::vector<double>{0.0, 0.5, 1.0}));
}

TEST(SignalLoggerTest, WithoutObserversTheInputIsNotEvaluated) {
  SignalLogger* logger;
  int evaluations = 0;
  auto diagram = RampWithLogger(0.1, &logger, &evaluations);
  Simulator sim(*diagram);
  sim.AdvanceTo(1.0);
  EXPECT_EQ(evaluations, 0);
}

}  // namespace
}  // namespace iac
