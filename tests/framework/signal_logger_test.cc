#include "framework/signal_logger.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/time_function_source.h"
#include "framework/simulator.h"

namespace iac {
namespace {

std::unique_ptr<Diagram> RampWithLogger(double period, SignalLogger** logger) {
  DiagramBuilder builder("logged");
  auto& ramp =
      builder.Add<TimeFunctionSource>("ramp", 2, [](double t, Eigen::Ref<Eigen::VectorXd> y) {
        y[0] = t;
        y[1] = 2.0 * t;
      });
  *logger = &builder.Add<SignalLogger>("log", std::vector<std::string>{"a", "b"}, period, 16);
  builder.Connect(ramp.output("y"), (*logger)->input("u"));
  return builder.Build();
}

TEST(SignalLoggerTest, PeriodicLogRecordsEachSampleTime) {
  SignalLogger* logger;
  auto diagram = RampWithLogger(0.25, &logger);
  Simulator sim(*diagram);
  sim.AdvanceTo(1.0);
  const SignalLog& log = logger->log(sim.context());
  ASSERT_EQ(log.num_samples(), 5);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(log.times()[k], 0.25 * k);
    EXPECT_EQ(log.value(k, 1), 0.5 * k);
  }
  std::ostringstream csv;
  log.WriteCsv(csv, logger->column_names());
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')), "t,a,b");
  EXPECT_NE(csv.str().find("\n0.5,0.5,1\n"), std::string::npos) << csv.str();
}

TEST(SignalLoggerTest, PerStepLogRecordsTheInitialTimeAndEveryStep) {
  SignalLogger* logger;
  auto diagram = RampWithLogger(0.0, &logger);
  SimulatorConfig config;
  config.fixed_step = 0.1;
  Simulator sim(*diagram, nullptr, config);
  sim.AdvanceTo(1.0);
  const SignalLog& log = logger->log(sim.context());
  EXPECT_EQ(log.num_samples(), sim.statistics().steps_taken + 1);
  EXPECT_EQ(log.times().front(), 0.0);
  EXPECT_EQ(log.times().back(), 1.0);
}

TEST(SignalLoggerTest, WriteCsvNamesAFileItCannotWrite) {
  SignalLogger* logger;
  auto diagram = RampWithLogger(0.5, &logger);
  auto context = diagram->CreateDefaultContext();
  EXPECT_THROW(logger->WriteCsv(*context, "/nonexistent/dir/x.csv"), std::runtime_error);
}

}  // namespace
}  // namespace iac
