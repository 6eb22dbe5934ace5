#include "blocks/estimation/integrated_adaptive_estimator.h"

#include <cmath>
#include <memory>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "blocks/control/joint_space_computed_torque.h"
#include "blocks/estimation/inverse_estimate.h"
#include "framework/diagram_builder.h"
#include "framework/primitives/constant.h"
#include "framework/primitives/time_function_source.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/simulator.h"
#include "tests/blocks/toy_plant.h"

namespace iac {
namespace {

using testing::ToyPlant;

// A persistently exciting torque (eq. 43): four incommensurate frequencies.
Eigen::Vector2d ExcitingTorque(double t) {
  // Several periods in each 0.1 s reset window.
  return {5.0 * std::sin(37.0 * t) + 2.5 * std::cos(61.0 * t),
          4.0 * std::cos(29.0 * t) + 2.0 * std::sin(53.0 * t)};
}

Eigen::Matrix2d TrueM() { return (Eigen::Matrix2d() << 2.0, 0.5, 0.5, 1.0).finished(); }
Eigen::Vector2d TrueB() { return {0.3, -0.2}; }

// x = [m_1; b_1; m_2; b_2] as an r x m matrix whose column i is x_i.
Eigen::MatrixXd AsColumns(const Eigen::VectorXd& x, int r, int m) {
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), r, m);
}

Eigen::VectorXd TrueX() {
  Eigen::VectorXd x(6);
  x << TrueM().row(0).transpose(), TrueB()(0), TrueM().row(1).transpose(), TrueB()(1);
  return x;
}

// A diagram: torque source -> estimator.u, z = M u + b -> estimator.z.
struct OpenLoop {
  std::unique_ptr<Diagram> diagram;
  const IntegratedAdaptiveEstimator* estimator = nullptr;
};

OpenLoop MakeOpenLoop(IntegratedAdaptiveEstimatorConfig config,
                      std::function<Eigen::Vector2d(double)> torque = ExcitingTorque) {
  DiagramBuilder builder("open_loop");
  auto& u = builder.Add<TimeFunctionSource>(
      "u", 2, [torque](double t, Eigen::Ref<Eigen::VectorXd> y) { y = torque(t); });
  auto& z = builder.Add<TimeFunctionSource>(
      "z", 2,
      [torque](double t, Eigen::Ref<Eigen::VectorXd> y) { y = TrueM() * torque(t) + TrueB(); });
  auto& est = builder.Add<IntegratedAdaptiveEstimator>("estimator", std::move(config));
  builder.Connect(u.output("y"), est.input("u"));
  builder.Connect(z.output("y"), est.input("z"));
  OpenLoop loop;
  loop.estimator = &est;
  loop.diagram = builder.Build();
  return loop;
}

SimulatorConfig Rk4(double h) {
  SimulatorConfig c;
  c.integrator = IntegrationScheme::kRungeKutta4;
  c.fixed_step = h;
  return c;
}

// The integral of c c^T over [a, b] with c = [u; 1], by composite Simpson (h = 1e-5).
Eigen::Matrix3d IntegralCct(double a, double b) {
  const int N = std::max(2, 2 * static_cast<int>(std::ceil((b - a) / 2e-5)));
  const double h = (b - a) / N;
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (int k = 0; k <= N; ++k) {
    Eigen::Vector3d c;
    c << ExcitingTorque(a + k * h), 1.0;
    const double w = (k == 0 || k == N) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += w * c * c.transpose();
  }
  return sum * h / 3.0;
}

// Eq. (33) restarted at the last reset t_a: x_e(t) = [P0^-1 + int C^T C]^-1 P0^-1 x_e(t_a)
// (row by row with the shared P), i.e. the batch least-squares estimate.
Eigen::VectorXd BatchLeastSquares(const Eigen::VectorXd& xbar_a, double a, double b, double k0) {
  const Eigen::Matrix3d Omega = Eigen::Matrix3d::Identity() / k0 + IntegralCct(a, b);
  const Eigen::MatrixXd Xe_a = AsColumns(xbar_a - TrueX(), 3, 2);
  const Eigen::MatrixXd Xe = Omega.ldlt().solve(Xe_a / k0);
  return Eigen::Map<const Eigen::VectorXd>(Xe.data(), 6) + TrueX();
}

TEST(IntegratedAdaptiveEstimator, ConvergesToConstantXWithPersistentExcitation) {
  IntegratedAdaptiveEstimatorConfig config;  // information form, k0 = 50, resets every 0.1 s
  OpenLoop loop = MakeOpenLoop(config);
  Simulator sim(*loop.diagram, nullptr, Rk4(1e-3));
  const Eigen::VectorXd xe0 = IntegratedAdaptiveEstimator::IdentityEstimate(2, 2) - TrueX();
  ASSERT_TRUE(sim.AdvanceTo(1.0).reached_end());
  const double e1 = (loop.estimator->CalcEstimate(sim.context()) - TrueX()).norm();
  ASSERT_TRUE(sim.AdvanceTo(5.0).reached_end());
  const double e5 = (loop.estimator->CalcEstimate(sim.context()) - TrueX()).norm();
  EXPECT_LT(e1, 0.5 * xe0.norm());
  EXPECT_LT(e5, 1e-8 * xe0.norm());
  EXPECT_LT(e5, 1e-3 * e1);
}

TEST(IntegratedAdaptiveEstimator, EqualsBatchLeastSquaresOfEq33BetweenResets) {
  IntegratedAdaptiveEstimatorConfig config;
  config.k0 = 50.0;
  config.reset_period = 0.1;
  config.initial_estimate = IntegratedAdaptiveEstimator::IdentityEstimate(2, 2);
  OpenLoop loop = MakeOpenLoop(config);
  Simulator sim(*loop.diagram, nullptr, Rk4(2e-4));
  Eigen::VectorXd xbar_reset = config.initial_estimate;  // xbar at the last reset
  double t_reset = 0.0;
  int checks = 0;
  for (int k = 1; k <= 12; ++k) {
    const double t = 0.025 * k;  // 0.025 ... 0.3, including the reset times 0.1, 0.2, 0.3
    ASSERT_TRUE(sim.AdvanceTo(t).reached_end());
    // At a reset time this is the pre-reset estimate: equality also shows xbar is kept.
    const Eigen::VectorXd expected = BatchLeastSquares(xbar_reset, t_reset, t, config.k0);
    const Eigen::VectorXd xbar = sim.context().Eval(loop.estimator->output("xbar"));
    EXPECT_LT((xbar - expected).norm(), 1e-8) << "t = " << t;
    ++checks;
    if (k % 4 == 0) {  // t is a reset time: the window restarts with xbar kept
      xbar_reset = xbar;
      t_reset = t;
    }
  }
  EXPECT_EQ(checks, 12);
  // And the estimate did move: the comparison is not between two constants.
  EXPECT_GT((xbar_reset - config.initial_estimate).norm(), 0.1);
}

TEST(IntegratedAdaptiveEstimator, CovarianceAndInformationFormsAgree) {
  for (double forgetting : {0.0, 2.0}) {
    IntegratedAdaptiveEstimatorConfig info;
    info.forgetting = forgetting;
    IntegratedAdaptiveEstimatorConfig cov = info;
    cov.form = EstimatorForm::kCovariance;
    OpenLoop a = MakeOpenLoop(info), b = MakeOpenLoop(cov);
    // The covariance form is stiff right after a reset (time constant 1 / (k0 |c|^2)):
    // a small step makes its integration error negligible.
    Simulator sa(*a.diagram, nullptr, Rk4(1e-5)), sb(*b.diagram, nullptr, Rk4(1e-5));
    for (double t : {0.03, 0.1, 0.17, 0.35}) {
      ASSERT_TRUE(sa.AdvanceTo(t).reached_end());
      ASSERT_TRUE(sb.AdvanceTo(t).reached_end());
      EXPECT_LT((a.estimator->CalcEstimate(sa.context()) - b.estimator->CalcEstimate(sb.context()))
                    .norm(),
                1e-8)
          << "t = " << t << ", forgetting = " << forgetting;
      EXPECT_LT(
          (a.estimator->CalcCovariance(sa.context()) - b.estimator->CalcCovariance(sb.context()))
              .norm(),
          1e-8 * info.k0)
          << "t = " << t;
    }
  }
}

double Lyapunov(const IntegratedAdaptiveEstimator& est, const Context& context) {
  // Eq. (35) with the shared P: V = sum_i x_e,i^T P^-1 x_e,i.
  const Eigen::MatrixXd Xe = AsColumns(est.CalcEstimate(context) - TrueX(), 3, 2);
  return (Xe.transpose() * est.CalcInformation(context) * Xe).trace();
}

TEST(IntegratedAdaptiveEstimator, LyapunovFunctionNeverIncreasesBetweenResets) {
  for (EstimatorForm form : {EstimatorForm::kInformation, EstimatorForm::kCovariance}) {
    IntegratedAdaptiveEstimatorConfig config;
    config.form = form;
    OpenLoop loop = MakeOpenLoop(config);
    Simulator sim(*loop.diagram, nullptr, Rk4(1e-6));
    const OutputPort& g = loop.estimator->output("innovation");
    double V = Lyapunov(*loop.estimator, sim.context());
    double g2 = sim.context().Eval(g).squaredNorm();
    const double dt = 1e-4;
    int decreases = 0;
    for (int k = 1; k <= 2500; ++k) {
      const double t = k * dt;
      ASSERT_TRUE(sim.AdvanceTo(t - 0.5 * dt).reached_end());
      const double g2_mid = sim.context().Eval(g).squaredNorm();
      ASSERT_TRUE(sim.AdvanceTo(t).reached_end());
      const double V_next = Lyapunov(*loop.estimator, sim.context());
      const double g2_next = sim.context().Eval(g).squaredNorm();
      const bool reset = k % 1000 == 0;  // at t = 0.1, 0.2 the reset changes P (V may jump)
      if (!reset) {
        EXPECT_LE(V_next, V * (1.0 + 1e-12)) << "t = " << t;
        // Eqs. (36-37): dV/dt = -|C x_e|^2 = -|innovation|^2 (Simpson over the interval).
        const double integral = dt / 6.0 * (g2 + 4.0 * g2_mid + g2_next);
        EXPECT_NEAR(V_next - V, -integral, 1e-3 * integral + 1e-14 * V) << "t = " << t;
        decreases += V_next < V;
      }
      V = V_next;
      g2 = g2_next;
    }
    EXPECT_GT(decreases, 2400);
  }
}

TEST(IntegratedAdaptiveEstimator, ResetsHappenExactlyAtTheResetTimes) {
  const double k0 = 50.0;
  const Eigen::MatrixXd P0 = k0 * Eigen::MatrixXd::Identity(3, 3);
  for (EstimatorForm form : {EstimatorForm::kInformation, EstimatorForm::kCovariance}) {
    // Periodic, every 0.1 s.
    IntegratedAdaptiveEstimatorConfig config;
    config.form = form;
    OpenLoop loop = MakeOpenLoop(config);
    // Steps that do not divide 0.1 (the simulator must cut them at t_r); the covariance form
    // is stiff right after a reset and needs a smaller one.
    const double h = form == EstimatorForm::kInformation ? 0.03 : 7e-4;
    Simulator sim(*loop.diagram, nullptr, Rk4(h));
    ASSERT_TRUE(sim.AdvanceTo(0.099).reached_end());
    EXPECT_GT((loop.estimator->CalcCovariance(sim.context()) - P0).norm(), 1.0);
    const Eigen::VectorXd xbar_before = loop.estimator->CalcEstimate(sim.context());
    ASSERT_TRUE(sim.AdvanceTo(0.1).reached_end());  // events at t_end fire
    EXPECT_LT((loop.estimator->CalcCovariance(sim.context()) - P0).norm(), 1e-12 * k0);
    EXPECT_GT((loop.estimator->CalcEstimate(sim.context()) - xbar_before).norm(), 0.0);
    ASSERT_TRUE(sim.AdvanceTo(0.19).reached_end());
    EXPECT_GT((loop.estimator->CalcCovariance(sim.context()) - P0).norm(), 1.0);
    ASSERT_TRUE(sim.AdvanceTo(0.2).reached_end());
    EXPECT_LT((loop.estimator->CalcCovariance(sim.context()) - P0).norm(), 1e-12 * k0);

    // An explicit list: resets at 0.05 and 0.17 only.
    IntegratedAdaptiveEstimatorConfig listed;
    listed.form = form;
    listed.reset_times = {0.17, 0.05};
    OpenLoop loop2 = MakeOpenLoop(listed);
    Simulator sim2(*loop2.diagram, nullptr, Rk4(h));
    ASSERT_TRUE(sim2.AdvanceTo(0.05).reached_end());
    EXPECT_LT((loop2.estimator->CalcCovariance(sim2.context()) - P0).norm(), 1e-12 * k0);
    ASSERT_TRUE(sim2.AdvanceTo(0.1).reached_end());
    EXPECT_GT((loop2.estimator->CalcCovariance(sim2.context()) - P0).norm(), 1.0);
    ASSERT_TRUE(sim2.AdvanceTo(0.17).reached_end());
    EXPECT_LT((loop2.estimator->CalcCovariance(sim2.context()) - P0).norm(), 1e-12 * k0);
  }
}

TEST(IntegratedAdaptiveEstimator, ConstantInputOutputErrorVanishesWhileXNeedNot) {
  // Open loop, constant u, no resets: eq. (33) in closed form,
  // x_e(t) = (I / k0 + t c c^T)^-1 x_e(0) / k0 -> (I - c c^T / |c|^2) x_e(0).
  IntegratedAdaptiveEstimatorConfig config;
  config.reset_period = 0.0;
  const Eigen::Vector2d u0(0.7, -0.4);
  OpenLoop loop = MakeOpenLoop(config, [u0](double) { return u0; });
  Simulator sim(*loop.diagram, nullptr, Rk4(1e-3));
  const Eigen::Vector3d c(u0(0), u0(1), 1.0);
  const Eigen::MatrixXd Xe0 =
      AsColumns(IntegratedAdaptiveEstimator::IdentityEstimate(2, 2) - TrueX(), 3, 2);
  const OutputPort& g = loop.estimator->output("innovation");
  for (double t : {1.0, 10.0, 100.0}) {
    ASSERT_TRUE(sim.AdvanceTo(t).reached_end());
    const Eigen::Matrix3d Omega = Eigen::Matrix3d::Identity() / config.k0 + t * c * c.transpose();
    const Eigen::MatrixXd Xe = Omega.ldlt().solve(Xe0 / config.k0);
    const Eigen::MatrixXd Xe_sim =
        AsColumns(loop.estimator->CalcEstimate(sim.context()) - TrueX(), 3, 2);
    // Round-off grows with the condition of Omega, about k0 t |c|^2.
    const double tolerance = 1e-11 * (1.0 + config.k0 * t * c.squaredNorm());
    EXPECT_LT((Xe_sim - Xe).norm(), tolerance) << "t = " << t;
    // The innovation -C x_e decays like 1 / (1 + k0 t |c|^2) ...
    const Eigen::VectorXd innovation = sim.context().Eval(g);
    EXPECT_LT((innovation + Xe_sim.transpose() * c).norm(), 1e-12);
    EXPECT_NEAR(innovation.norm(),
                (Xe0.transpose() * c).norm() / (1.0 + config.k0 * t * c.squaredNorm()), 1e-9);
  }
  // ... while x_e tends to the part of x_e(0) that c cannot see.
  const Eigen::MatrixXd Xe_sim =
      AsColumns(loop.estimator->CalcEstimate(sim.context()) - TrueX(), 3, 2);
  const Eigen::MatrixXd Xe_inf =
      (Eigen::Matrix3d::Identity() - c * c.transpose() / c.squaredNorm()) * Xe0;
  EXPECT_LT((Xe_sim - Xe_inf).norm(), 1e-3 * Xe0.norm());
  EXPECT_GT(Xe_sim.norm(), 0.3 * Xe0.norm());
}

// Joint-space computed torque (eq. 4) on qdd = M u + b with the estimate (Sec. IV), to a
// constant set point, which is not exciting (u tends to a constant, eq. 44). Returns the
// final |e|, |v|, |innovation| and |x_e|.
Eigen::Vector4d RegulateToSetPoint(InverseSymmetry symmetry) {
  const Eigen::Vector2d q_d(0.4, -0.3);
  DiagramBuilder builder("closed_loop");
  auto& plant = builder.Add<ToyPlant>("plant", TrueM(), TrueB(), Eigen::Vector2d::Zero(),
                                      Eigen::Vector2d::Zero());
  IntegratedAdaptiveEstimatorConfig config;  // the paper's k0 = 50, resets every 0.1 s
  auto& est = builder.Add<IntegratedAdaptiveEstimator>("estimator", config);
  auto& inverse = builder.Add<InverseEstimate>("inverse", 2, 1e-6, symmetry);
  auto& law = builder.Add<JointSpaceComputedTorque>("law", 2);
  builder.Connect(plant.output("q"), law.input("q"));
  builder.Connect(plant.output("v"), law.input("v"));
  builder.FixInput(law.input("q_d"), q_d);
  builder.FixInput(law.input("v_d"), Eigen::Vector2d::Zero());
  builder.FixInput(law.input("qdd_d"), Eigen::Vector2d::Zero());
  builder.Connect(est.output("xbar"), inverse.input("xbar"));
  builder.Connect(inverse.output("H"), law.input("H"));
  builder.Connect(inverse.output("V"), law.input("V"));
  builder.Connect(law.output("u"), plant.input("u"));
  builder.Connect(law.output("u"), est.input("u"));
  builder.Connect(plant.output("qdd"), est.input("z"));
  auto diagram = builder.Build();
  Simulator sim(*diagram, nullptr, Rk4(1e-3));
  EXPECT_TRUE(sim.AdvanceTo(30.0).reached_end());
  const Eigen::VectorXd q = sim.context().Eval(plant.output("q"));
  const Eigen::VectorXd v = sim.context().Eval(plant.output("v"));
  return {(q - q_d).norm(), v.norm(), sim.context().Eval(est.output("innovation")).norm(),
          (est.CalcEstimate(sim.context()) - plant.x()).norm()};
}

TEST(IntegratedAdaptiveEstimator, ClosedLoopNonExcitingTrackingErrorVanishesWhileXNeedNot) {
  const Eigen::Vector4d r = RegulateToSetPoint(InverseSymmetry::kKeepSkew);
  EXPECT_LT(r(0), 1e-8);  // e -> 0 (eq. 40)
  EXPECT_LT(r(1), 1e-8);
  EXPECT_LT(r(2), 1e-10);  // C x_e -> 0 (eq. 39)
  EXPECT_GT(r(3), 0.05);   // x_e does not (eq. 45 fails)
}

TEST(IntegratedAdaptiveEstimator, SymmetrizingTheEstimateLeavesASteadyTrackingError) {
  // Documents why InverseEstimate keeps the skew part by default: with Hbar = S^-1 the law
  // no longer inverts the estimator's model, and the loop settles with e != 0 while the
  // innovation vanishes.
  const Eigen::Vector4d r = RegulateToSetPoint(InverseSymmetry::kSymmetrize);
  EXPECT_GT(r(0), 1e-3);
  EXPECT_LT(r(2), 1e-10);
}

TEST(IntegratedAdaptiveEstimator, SampledFormEqualsContinuousFormWithHeldTorques) {
  // With u held over each sample, the integral of c z over a sample is c times the velocity
  // increment: the sampled form (no acceleration measured) equals the continuous one.
  const double T = 1e-3;
  for (double forgetting : {0.0}) {
    DiagramBuilder builder("held");
    auto& source = builder.Add<TimeFunctionSource>(
        "u", 2, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y = ExcitingTorque(t); });
    auto& hold = builder.Add<ZeroOrderHold>("hold", T, Eigen::VectorXd::Zero(2));
    auto& plant = builder.Add<ToyPlant>("plant", TrueM(), TrueB(), Eigen::Vector2d::Zero(),
                                        Eigen::Vector2d(0.1, -0.2));
    IntegratedAdaptiveEstimatorConfig continuous;
    continuous.forgetting = forgetting;
    IntegratedAdaptiveEstimatorConfig sampled = continuous;
    sampled.form = EstimatorForm::kSampled;
    sampled.sample_period = T;
    auto& est_c = builder.Add<IntegratedAdaptiveEstimator>("continuous", continuous);
    auto& est_s = builder.Add<IntegratedAdaptiveEstimator>("sampled", sampled);
    builder.Connect(source.output("y"), hold.input("u"));
    builder.Connect(hold.output("y"), plant.input("u"));
    builder.Connect(hold.output("y"), est_c.input("u"));
    builder.Connect(hold.output("y"), est_s.input("u"));
    builder.Connect(plant.output("qdd"), est_c.input("z"));
    builder.Connect(plant.output("v"), est_s.input("v"));
    auto diagram = builder.Build();
    Simulator sim(*diagram, nullptr, Rk4(T));
    for (double t : {0.05, 0.1, 0.123, 0.25, 1.0}) {
      ASSERT_TRUE(sim.AdvanceTo(t).reached_end());
      const Eigen::VectorXd xc = est_c.CalcEstimate(sim.context());
      const Eigen::VectorXd xs = est_s.CalcEstimate(sim.context());
      EXPECT_LT((xc - xs).norm(), 1e-8) << "t = " << t;
      EXPECT_LT(
          (est_c.CalcInformation(sim.context()) - est_s.CalcInformation(sim.context())).norm(),
          1e-8)
          << "t = " << t;
    }
    EXPECT_LT((est_s.CalcEstimate(sim.context()) - TrueX()).norm(), 1e-3);
    // The sampled innovation is the mean of z - C xbar over the last sample: small once
    // converged.
    EXPECT_LT(sim.context().Eval(est_s.output("innovation")).norm(), 1e-3);
  }
}

TEST(IntegratedAdaptiveEstimator, ContextParametersTakeEffect) {
  // "k0" from the context sets P(0) (the initialization event) and every later reset.
  IntegratedAdaptiveEstimatorConfig config;
  OpenLoop loop = MakeOpenLoop(config);
  auto context = loop.diagram->CreateDefaultContext();
  context->SetParameter(*loop.estimator, "k0", Eigen::VectorXd::Constant(1, 5.0));
  Simulator sim(*loop.diagram, std::move(context), Rk4(1e-3));
  ASSERT_TRUE(sim.AdvanceTo(0.0).reached_end());
  EXPECT_LT((loop.estimator->CalcCovariance(sim.context()) - 5.0 * Eigen::MatrixXd::Identity(3, 3))
                .norm(),
            1e-12);
  ASSERT_TRUE(sim.AdvanceTo(0.1).reached_end());
  EXPECT_LT((loop.estimator->CalcCovariance(sim.context()) - 5.0 * Eigen::MatrixXd::Identity(3, 3))
                .norm(),
            1e-12);
  // A bad value never reaches the simulation: the context rejects it.
  EXPECT_THAT(
      [&] {
        sim.mutable_context().SetParameter(*loop.estimator, "k0",
                                           Eigen::VectorXd::Constant(1, -1.0));
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::StrEq("parameter 'k0' of block 'estimator' must be > 0, got -1")));
}

TEST(IntegratedAdaptiveEstimator, InitialEstimateParameterAndGeneralMeasurementSize) {
  // m = 5 rows (e.g. joint plus spacecraft accelerations), n_u = 2.
  IntegratedAdaptiveEstimatorConfig config;
  config.num_measurements = 5;
  IntegratedAdaptiveEstimator est("estimator", config);
  EXPECT_EQ(est.input("z").size(), 5);
  EXPECT_EQ(est.output("xbar").rows(), 3);
  EXPECT_EQ(est.output("xbar").cols(), 5);
  auto context = est.CreateDefaultContext();
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(15, -1.0, 2.0);
  context->SetParameter(est, "initial_estimate", x);
  context->FixInput(est.input("u"), Eigen::Vector2d(0.5, 2.0));
  context->FixInput(est.input("z"), Eigen::VectorXd::Ones(5));
  // The initialization event (at the simulation's start) takes the context's estimate.
  Simulator simulator(est, std::move(context));
  ASSERT_TRUE(simulator.AdvanceTo(0.0).reached_end());
  const Context& c = simulator.context();
  EXPECT_LT((c.Eval(est.output("xbar")) - x).norm(), 1e-14);
  const Eigen::MatrixXd X = AsColumns(x, 3, 5);
  const Eigen::VectorXd expected =
      Eigen::VectorXd::Ones(5) - X.transpose() * Eigen::Vector3d(0.5, 2.0, 1.0);
  EXPECT_LT((c.Eval(est.output("innovation")) - expected).norm(), 1e-14);
}

TEST(IntegratedAdaptiveEstimator, RejectsInvalidConfigurationNamingTheBlock) {
  IntegratedAdaptiveEstimatorConfig bad;
  bad.k0 = 0.0;
  EXPECT_THAT([&] { IntegratedAdaptiveEstimator("est", bad); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("parameter 'k0' of block 'est' must be > 0, got 0")));
  IntegratedAdaptiveEstimatorConfig wrong_size;
  wrong_size.initial_estimate = Eigen::VectorXd::Zero(5);
  EXPECT_THAT(
      [&] { IntegratedAdaptiveEstimator("est", wrong_size); },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("initial_estimate")));
  IntegratedAdaptiveEstimatorConfig negative_reset;
  negative_reset.reset_times = {0.1, -0.2};
  EXPECT_THROW(IntegratedAdaptiveEstimator("est", negative_reset), std::invalid_argument);
}

}  // namespace
}  // namespace iac
