#include "framework/simulator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/numerical_failure.h"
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
  const SimulationResult result = sim.AdvanceTo(1.0);
  EXPECT_EQ(result.outcome, SimulationOutcome::kStepTooSmall);
  EXPECT_EQ(result.where, "integrator");
  EXPECT_NE(result.message.find("the adaptive step fell to "), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("below min_step = 0.001 s"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("at t = 0 s"), std::string::npos) << result.message;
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
  EXPECT_EQ(result.where, "source.y");
  EXPECT_EQ(result.message.rfind("output 'source.y' is not finite at t = 0.5", 0), 0u)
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

namespace iac {
namespace {

using testing::HarmonicOscillator;

/// Records in "log" = (initialized count, value seen by the first timed event at t0) and
/// sets "x" from its parameter "start" at initialization.
class Initialized : public LeafBlock {
 public:
  explicit Initialized(std::string name) : LeafBlock(std::move(name)) {
    start_ = &DeclareScalarParameter("start", 1.0);
    x_ = &DeclareDiscreteState("x", Eigen::VectorXd::Zero(1));
    initializations_ = &DeclareDiscreteValue<int>("initializations", 0);
    seen_ = &DeclareDiscreteState("seen", Eigen::VectorXd::Constant(1, -1.0));
    DeclareInitializationEvent("init", Bind(&Initialized::Init));
    DeclareEventTimes("look", {0.0}, [this](const BlockContext& pre, StateUpdate& next) {
      seen_->Mutable(next) = x_->Get(pre);
    });
  }
  const StateGroup* x_;
  const DiscreteValue<int>* initializations_;
  const StateGroup* seen_;

 private:
  void Init(const BlockContext& pre, StateUpdate& next) const {
    x_->Mutable(next)[0] = start_->Scalar(pre);
    initializations_->Set(next, initializations_->Get(pre) + 1);
  }
  const Parameter* start_;
};

TEST(SimulatorInitializationTest, RunsOnceBeforeTheFirstEventsWithTheContextsParameters) {
  Initialized block("b");
  auto context = block.CreateDefaultContext();
  context->SetParameter(block, "start", Eigen::VectorXd::Constant(1, 7.0));
  Simulator simulator(block, std::move(context));
  const BlockContext& c = simulator.context().block_context(block);
  EXPECT_EQ(block.initializations_->Get(c), 0);  // not before the simulation starts
  ASSERT_TRUE(simulator.AdvanceTo(0.5).reached_end());
  EXPECT_EQ(block.x_->Get(c)[0], 7.0);
  EXPECT_EQ(block.seen_->Get(c)[0], 7.0);  // the t = 0 event saw the initialized state
  ASSERT_TRUE(simulator.AdvanceTo(1.0).reached_end());
  EXPECT_EQ(block.initializations_->Get(c), 1);
}

/// Fails numerically in the place chosen: its output "y", its derivative, or an event.
class Failing : public LeafBlock {
 public:
  enum class Where { kOutput, kDerivative, kEvent };
  Failing(std::string name, Where where) : LeafBlock(std::move(name)), where_(where) {
    x_ = &DeclareContinuousState("x", Eigen::VectorXd::Zero(1));
    DeclareOutput(
        "y", 1,
        [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
          if (where_ == Where::kOutput && c.time() >= 0.25) {
            throw NumericalFailure("the matrix is not positive definite");
          }
          y = x_->Get(c);
        },
        Feedthrough::None());
    DeclareEventTimes("reset", {0.5}, [this](const BlockContext&, StateUpdate&) {
      if (where_ == Where::kEvent) throw NumericalFailure("the factorization failed");
    });
  }
  void CalcTimeDerivatives(const BlockContext& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    if (where_ == Where::kDerivative && c.time() >= 0.125) throw NumericalFailure("Simbody: bad");
    x_->Derivative(xdot)[0] = 1.0;
  }

 private:
  Where where_;
  const StateGroup* x_;
};

SimulationResult RunFailing(Failing::Where where) {
  DiagramBuilder builder("root");
  auto& failing = builder.Add<Failing>("f", where);
  builder.ExportOutput(failing.output("y"), "y");
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.set_monitor([&](const Context& context) {
    context.Eval(diagram->output("y"));
    return MonitorVerdict{};
  });
  return simulator.AdvanceTo(1.0);
}

TEST(SimulatorFailureTest, EveryNumericalFailureEndsAsAnOutcomeNamingWhereAndWhen) {
  const SimulationResult output = RunFailing(Failing::Where::kOutput);
  EXPECT_EQ(output.outcome, SimulationOutcome::kNumericalFailure);
  EXPECT_EQ(output.where, "f.y");
  EXPECT_EQ(output.message.rfind(
                "output 'f.y' failed: the matrix is not positive definite at t = 0.25", 0),
            0u)
      << output.message;
  EXPECT_NEAR(output.time, 0.25, 1e-12);

  const SimulationResult derivative = RunFailing(Failing::Where::kDerivative);
  EXPECT_EQ(derivative.outcome, SimulationOutcome::kNumericalFailure);
  EXPECT_EQ(derivative.where, "f");
  EXPECT_NE(
      derivative.message.find("the time derivatives of block 'f' failed: Simbody: bad at t = "),
      std::string::npos)
      << derivative.message;

  const SimulationResult event = RunFailing(Failing::Where::kEvent);
  EXPECT_EQ(event.outcome, SimulationOutcome::kNumericalFailure);
  EXPECT_EQ(event.where, "f: event 'reset'");
  EXPECT_EQ(event.message,
            "event 'reset' of block 'f' failed: the factorization failed at t = 0.5 s");
  EXPECT_EQ(event.time, 0.5);
}

TEST(SimulatorFailureTest, TheInterruptFlagStopsTheRunAtTheNextStep) {
  HarmonicOscillator osc("osc", 1.0, 1.0, 0.0);
  Simulator simulator(osc);
  std::atomic<bool> stop{false};
  simulator.set_interrupt_flag(&stop);
  simulator.set_monitor([&](const Context& c) {
    if (c.time() >= 0.5) stop = true;
    return MonitorVerdict{};
  });
  const SimulationResult result = simulator.AdvanceTo(10.0);
  EXPECT_EQ(result.outcome, SimulationOutcome::kInterrupted);
  EXPECT_NEAR(result.time, 0.5, 1e-9);
  EXPECT_STREQ(OutcomeName(result.outcome), "interrupted");
}

}  // namespace
}  // namespace iac
