#include "framework/simulator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/constant.h"
#include "framework/primitives/integrator.h"
#include "framework/primitives/time_function_source.h"
#include "framework/primitives/zero_order_hold.h"
#include "tests/framework/test_blocks.h"

namespace iac {
namespace {

using testing::EventCounter;
using testing::HarmonicOscillator;

/// Final position error of x'' = -x, x(0) = 1, over 2 s with RK4 at step h.
double Rk4Error(double h) {
  HarmonicOscillator osc("osc", 1.0, 1.0, 0.0);
  SimulatorConfig config;
  config.fixed_step = h;
  Simulator sim(osc, nullptr, config);
  EXPECT_TRUE(sim.AdvanceTo(2.0).reached_end());
  return std::abs(sim.context().continuous_state()[0] - std::cos(2.0));
}

TEST(SimulatorTest, Rk4MatchesTheClosedFormAndConvergesAtFourthOrder) {
  const double e1 = Rk4Error(0.1), e2 = Rk4Error(0.05), e3 = Rk4Error(0.025);
  EXPECT_LT(e1, 1e-5);
  const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  EXPECT_NEAR(order12, 4.0, 0.15);
  EXPECT_NEAR(order23, 4.0, 0.15);
}

TEST(SimulatorTest, AdaptiveStepMeetsItsTolerance) {
  for (double tol : {1e-6, 1e-9}) {
    HarmonicOscillator osc("osc", 2.0, 1.0, 0.0);
    SimulatorConfig config;
    config.integrator = IntegrationScheme::kDormandPrince54;
    config.abs_tol = config.rel_tol = tol;
    Simulator sim(osc, nullptr, config);
    ASSERT_TRUE(sim.AdvanceTo(5.0).reached_end());
    const auto& x = sim.context().continuous_state();
    // Global error stays within a small multiple of the local tolerance over 10 periods/pi.
    EXPECT_LT(std::abs(x[0] - std::cos(10.0)), 100 * tol) << tol;
    EXPECT_LT(std::abs(x[1] + 2.0 * std::sin(10.0)), 200 * tol) << tol;
    EXPECT_DOUBLE_EQ(sim.context().time(), 5.0);
    EXPECT_GT(sim.statistics().steps_taken, 5);
    EXPECT_GE(sim.statistics().derivative_evaluations, 6 * sim.statistics().steps_taken);
  }
}

TEST(SimulatorTest, AdaptiveStepBelowMinimumIsAClearError) {
  HarmonicOscillator osc("osc", 1000.0, 1.0, 0.0);
  SimulatorConfig config;
  config.integrator = IntegrationScheme::kDormandPrince54;
  config.abs_tol = config.rel_tol = 1e-14;
  config.min_step = 1e-3;
  config.initial_step = 1e-2;
  Simulator sim(osc, nullptr, config);
  try {
    sim.AdvanceTo(1.0);
    FAIL() << "expected the minimum step to be violated";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("below min_step"), std::string::npos) << e.what();
  }
}

TEST(SimulatorTest, PeriodicEventsStayExactAfterAMillionPeriods) {
  EventCounter counter("c", 1e-3, 0.25e-3);
  Simulator sim(counter);
  ASSERT_TRUE(sim.AdvanceTo(1000.0).reached_end());
  const auto& d = sim.context().discrete_state();
  // Events at 0.25e-3 + k * 1e-3 for k = 0 .. 999999.
  EXPECT_EQ(d[0], 1e6);
  EXPECT_EQ(d[1], 0.25e-3 + 999999 * 1e-3);  // computed, not accumulated: bit-exact
  EXPECT_EQ(sim.statistics().events_handled, 1000000);
}

TEST(SimulatorTest, ListedEventsFireExactlyOnTimeAndOnce) {
  EventCounter counter("c", {0.3, 0.1, 0.7, 0.3});
  Simulator sim(counter);
  sim.AdvanceTo(0.3);  // events at t_end fire before returning
  EXPECT_EQ(sim.context().discrete_state()[0], 2.0);
  EXPECT_EQ(sim.context().discrete_state()[1], 0.3);
  sim.AdvanceTo(0.5);  // ... and not again
  EXPECT_EQ(sim.context().discrete_state()[0], 2.0);
  sim.AdvanceTo(1.0);
  EXPECT_EQ(sim.context().discrete_state()[0], 3.0);
  EXPECT_EQ(sim.context().discrete_state()[1], 0.7);
}

TEST(SimulatorTest, CoincidentEventsAllSeeThePreEventState) {
  // Two holds sample each other at the same instants: with simultaneous semantics they
  // swap values every period; with sequential updates both would end up equal.
  DiagramBuilder builder("swap");
  auto& a = builder.Add<ZeroOrderHold>("a", 0.1, Eigen::VectorXd::Constant(1, 1.0));
  auto& b = builder.Add<ZeroOrderHold>("b", 0.1, Eigen::VectorXd::Constant(1, 2.0));
  builder.Connect(a.output("y"), b.input("u"));
  builder.Connect(b.output("y"), a.input("u"));
  auto diagram = builder.Build();
  Simulator sim(*diagram);
  sim.AdvanceTo(0.0);  // the samples at t = 0
  EXPECT_EQ(sim.context().Eval(a.output("y"))[0], 2.0);
  EXPECT_EQ(sim.context().Eval(b.output("y"))[0], 1.0);
  sim.AdvanceTo(0.1);
  EXPECT_EQ(sim.context().Eval(a.output("y"))[0], 1.0);
  EXPECT_EQ(sim.context().Eval(b.output("y"))[0], 2.0);
}

TEST(SimulatorTest, HoldIntoIntegratorGivesTheExactStaircaseIntegral) {
  // u(t) = t sampled every 0.1 s and held, integrated: the integral of the staircase is
  // sum_k (0.1 k) * 0.1 — exact even though the steps are 0.03 s, since no step crosses
  // a sample.
  DiagramBuilder builder("stairs");
  auto& ramp = builder.Add<TimeFunctionSource>(
      "ramp", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = t; });
  auto& hold = builder.Add<ZeroOrderHold>("hold", 0.1, Eigen::VectorXd::Zero(1));
  auto& integral = builder.Add<Integrator>("integral", Eigen::VectorXd::Zero(1));
  builder.Connect(ramp.output("y"), hold.input("u"));
  builder.Connect(hold.output("y"), integral.input("u"));
  auto diagram = builder.Build();
  SimulatorConfig config;
  config.fixed_step = 0.03;
  Simulator sim(*diagram, nullptr, config);
  ASSERT_TRUE(sim.AdvanceTo(1.0).reached_end());
  double expected = 0.0;
  for (int k = 0; k < 10; ++k) expected += 0.1 * k * 0.1;
  EXPECT_NEAR(sim.context().continuous_state()[0], expected, 1e-14);
}

TEST(SimulatorTest, NonFiniteOutputStopsWithAReportNamingThePort) {
  DiagramBuilder builder("bad");
  auto& source =
      builder.Add<TimeFunctionSource>("source", 2, [](double t, Eigen::Ref<Eigen::VectorXd> y) {
        y[0] = 1.0;
        y[1] = t < 0.5 ? 1.0 : std::nan("");
      });
  auto& integral = builder.Add<Integrator>("integral", Eigen::VectorXd::Zero(2));
  builder.Connect(source.output("y"), integral.input("u"));
  auto diagram = builder.Build();
  Simulator sim(*diagram);
  const SimulationResult result = sim.AdvanceTo(1.0);
  EXPECT_EQ(result.outcome, SimulationOutcome::kNonFinite);
  EXPECT_NEAR(result.time, 0.5, 1e-3);
  EXPECT_NE(result.message.find("output 'source.y' is not finite"), std::string::npos)
      << result.message;
}

TEST(SimulatorTest, MonitorCanStopTheRun) {
  HarmonicOscillator osc("osc", 1.0, 1.0, 0.0);
  Simulator sim(osc);
  sim.set_monitor([](const Context& c) {
    MonitorVerdict v;
    if (c.continuous_state()[0] < 0.0) {
      v.stop = true;
      v.reason = "crossed zero";
    }
    return v;
  });
  const SimulationResult result = sim.AdvanceTo(10.0);
  EXPECT_EQ(result.outcome, SimulationOutcome::kStoppedByMonitor);
  EXPECT_EQ(result.message, "crossed zero");
  EXPECT_NEAR(result.time, M_PI / 2, 1e-3);
}

TEST(SimulatorTest, BadConfigurationAndBackwardTimeAreRejected) {
  HarmonicOscillator osc("osc", 1.0, 1.0, 0.0);
  SimulatorConfig config;
  config.fixed_step = 0.0;
  EXPECT_THROW(Simulator(osc, nullptr, config), std::invalid_argument);
  Simulator sim(osc);
  sim.AdvanceTo(1.0);
  EXPECT_THROW(sim.AdvanceTo(0.5), std::invalid_argument);
}

}  // namespace
}  // namespace iac
