#include "blocks/control/operational_space_computed_torque.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "blocks/diagnostics/spacecraft_loop_gain.h"
#include "plant/model/planar_setup.h"
#include "plant/model/reduced_dynamics.h"
#include "plant/model/task_kinematics.h"
#include "tests/blocks/robot_test_state.h"
#include "tests/blocks/spatial_law_rig.h"

namespace iac {
namespace {

using testing::PaperRobot;
using testing::PlantOracle;
using testing::TestQ;
using testing::TestV;

// The law fed with exact Hbar = H_m, Vbar = V_m at (q, v), and the oracle of the true plant.
struct Rig {
  explicit Rig(double payload, const Eigen::VectorXd& q = TestQ(),
               const Eigen::VectorXd& v = TestV())
      : truth(PaperRobot(payload)),
        law("law", PlanarSetup(truth)),
        oracle(truth, q, v),
        context(law.CreateDefaultContext()) {
    DynamicsModelData data = law.model().MakeData();
    law.model().CalcReducedDynamics(data, q, v, &dyn);
    law.model().CalcTaskKinematics(data, q, v, &kin);
    law.model().CalcGeneralizedJacobian(data, q, v, &J_star);
    context->FixInput(law.input("H"), Eigen::VectorXd(dyn.H_m.reshaped()));
    context->FixInput(law.input("V"), dyn.V_m);
    context->FixInput(law.input("q"), q);
    context->FixInput(law.input("v"), v);
  }
  Eigen::VectorXd Torque(const Eigen::Vector2d& Xdd_c, const Eigen::Vector3d& xdd_s) {
    context->FixInput(law.input("Xdd_c"), Xdd_c);
    context->FixInput(law.input("xdd_s"), xdd_s);
    return context->Eval(law.output("u"));
  }
  // Xdd of the true plant under u (eq. 48), and its base acceleration.
  Eigen::Vector2d EndEffectorAcceleration(const Eigen::VectorXd& u, Eigen::VectorXd* xdd_s) {
    Eigen::VectorXd qdd;
    oracle.Accelerations(u, &qdd, xdd_s);
    return kin.J_s * *xdd_s + kin.J_m * qdd + kin.bias;
  }
  // The exact torque for Xdd = Xdd_c: the fixed point of eq. (51) with the true xdd_s,
  // through the generalized Jacobian J* = J_m - J_s H_ss^-1 H_sm.
  Eigen::VectorXd ExactTorque(const Eigen::Vector2d& Xdd_c) const {
    const Eigen::Vector2d r = Xdd_c - kin.bias + kin.J_s * dyn.H_ss.ldlt().solve(dyn.V_s);
    const Eigen::VectorXd qdd = J_star.lu().solve(r);
    return dyn.H_m * qdd + dyn.V_m;
  }
  // G = J_m^-1 J_s H_ss^-1 H_sm, the gain of the held loop.
  Eigen::MatrixXd LoopGain() const {
    return kin.J_m.lu().solve(kin.J_s * dyn.H_ss.ldlt().solve(dyn.H_sm));
  }

  RobotParameters truth;
  OperationalSpaceComputedTorque law;
  PlantOracle oracle;
  std::unique_ptr<Context> context;
  ReducedDynamics dyn = ReducedDynamics::Sized(3, 2);
  TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  Eigen::MatrixXd J_star;  // the generalized Jacobian at (q, v)
};

TEST(OperationalSpaceComputedTorque, ExactModelAndMeasurementGiveTheCommandedAcceleration) {
  for (double payload : {0.0, 200.0}) {
    Rig rig(payload);
    const Eigen::Vector2d Xdd_c(0.3, -0.7);
    const Eigen::VectorXd u_star = rig.ExactTorque(Xdd_c);
    // The spacecraft acceleration that u* produces, measured on the true plant ...
    Eigen::VectorXd xdd_s;
    const Eigen::Vector2d Xdd_star = rig.EndEffectorAcceleration(u_star, &xdd_s);
    EXPECT_LT((Xdd_star - Xdd_c).norm(), 1e-9) << "payload " << payload;
    // ... fed to eq. (51) reproduces u*: the law is exact when its measurement is.
    const Eigen::VectorXd u = rig.Torque(Xdd_c, xdd_s);
    EXPECT_LT((u - u_star).norm(), 1e-9 * u_star.norm()) << "payload " << payload;
    Eigen::VectorXd xdd_s_again;
    EXPECT_LT((rig.EndEffectorAcceleration(u, &xdd_s_again) - Xdd_c).norm(), 1e-8);
    EXPECT_EQ(rig.context->Eval(rig.law.output("singular"))(0), 0.0);
  }
}

TEST(OperationalSpaceComputedTorque, HeldLoopConvergesAtTheSpectralRadiusOfG) {
  // A ZeroOrderHold on xdd_s makes eq. (51) the iteration u_k = f(xdd_s(u_(k-1))). With
  // exact Hbar it is affine: u_k - u* = H_m G^k H_m^-1 (u_0 - u*).
  double previous_rho = 0.0;
  for (double payload : {0.0, 200.0, 2000.0}) {
    Rig rig(payload);
    const Eigen::Vector2d Xdd_c(0.3, -0.7);
    const Eigen::VectorXd u_star = rig.ExactTorque(Xdd_c);
    const Eigen::MatrixXd G = rig.LoopGain();
    const double rho = G.eigenvalues().cwiseAbs().maxCoeff();
    Eigen::Vector3d xdd_s = Eigen::Vector3d::Zero();  // nothing measured yet
    Eigen::VectorXd u = rig.Torque(Xdd_c, xdd_s);
    const Eigen::VectorXd e0 = u - u_star;
    Eigen::MatrixXd Gk = Eigen::MatrixXd::Identity(2, 2);
    const int K = 12;
    for (int k = 1; k <= K; ++k) {
      Eigen::VectorXd measured;
      rig.EndEffectorAcceleration(u, &measured);
      xdd_s = measured;
      u = rig.Torque(Xdd_c, xdd_s);
      Gk = G * Gk;
      const Eigen::VectorXd predicted = rig.dyn.H_m * Gk * rig.dyn.H_m.lu().solve(e0);
      EXPECT_LT((u - u_star - predicted).norm(), 1e-8 * e0.norm())
          << "payload " << payload << ", k " << k;
    }
    // The observed rate is the spectral radius (Gelfand: |G^k|^(1/k) -> rho).
    const double rate = std::pow((u - u_star).norm() / e0.norm(), 1.0 / K);
    EXPECT_NEAR(rate, rho, 0.1 * rho + 1e-6) << "payload " << payload;
    // Heavier payloads next to the 500 kg spacecraft push rho toward 1.
    EXPECT_GT(rho, previous_rho) << "payload " << payload;
    previous_rho = rho;
  }
  EXPECT_GT(previous_rho, 0.99);  // 0.80, 0.97, 0.996 for 0, 200, 2000 kg
}

TEST(OperationalSpaceComputedTorque, DampsAndFlagsAKinematicSingularity) {
  // Arm stretched out (elbow angle 1e-4 rad): J_m is nearly singular.
  Rig rig(0.0, TestQ(1e-4));
  const Eigen::Vector2d Xdd_c(0.3, -0.7);
  const Eigen::VectorXd u = rig.Torque(Xdd_c, Eigen::Vector3d::Zero());
  EXPECT_EQ(rig.context->Eval(rig.law.output("singular"))(0), 1.0);
  // Bounded: the undamped inverse would be ~1/s_min times larger.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rig.kin.J_m);
  EXPECT_LT(svd.singularValues()(1), 1e-3);
  const Eigen::Vector2d r = Xdd_c - rig.kin.bias;
  const Eigen::VectorXd qdd_dls = rig.dyn.H_m.lu().solve(u - rig.dyn.V_m);
  EXPECT_LT(qdd_dls.norm(), r.norm() / 0.01);
  // And it is the damped solution J^T (J J^T + lambda^2 I)^-1 r with lambda ~ 0.1.
  const double s_min = svd.singularValues()(1);
  const double lambda2 = (1.0 - std::pow(s_min / 0.05, 2)) * 0.01;
  const Eigen::Matrix2d JJt =
      rig.kin.J_m * rig.kin.J_m.transpose() + lambda2 * Eigen::Matrix2d::Identity();
  EXPECT_LT((qdd_dls - rig.kin.J_m.transpose() * JJt.ldlt().solve(r)).norm(),
            1e-8 * qdd_dls.norm());
  // The settings are context parameters: a tiny threshold turns damping off.
  rig.context->SetParameter(rig.law, "singular_threshold", Eigen::VectorXd::Constant(1, 1e-9));
  EXPECT_EQ(rig.context->Eval(rig.law.output("singular"))(0), 0.0);
}

TEST(OperationalSpaceComputedTorque, PortsAreNamedAndSized) {
  OperationalSpaceComputedTorque law("law", PlanarSetup(PaperRobot(0.0)));
  EXPECT_EQ(law.input("Xdd_c").size(), 2);
  EXPECT_EQ(law.input("H").size(), 4);
  EXPECT_EQ(law.input("V").size(), 2);
  EXPECT_EQ(law.input("q").size(), 5);
  EXPECT_EQ(law.input("v").size(), 5);
  EXPECT_EQ(law.input("xdd_s").size(), 3);
  EXPECT_EQ(law.output("u").size(), 2);
  EXPECT_EQ(law.output("singular").size(), 1);
  EXPECT_THROW(OperationalSpaceComputedTorque("law", PlanarSetup(PaperRobot(0.0)),
                                              DampedLeastSquares{0.0, 0.1}),
               std::invalid_argument);
}

// The held eq. (51) loop on ETS-VII (pose task, free base, with the 410 kg target) and on
// the redundant 3-link arm (minimum-norm J_m^#, 200 kg). The law is affine in its xdd_s
// input, u = a + B xdd_s, and the robot's base acceleration affine in u, xdd_s = c + D u;
// the held loop's fixed point solves xdd_s = c + D (a + B xdd_s) directly (whether or not
// the loop converges to it), and its gain D B has the spectrum of G, which
// SpacecraftLoopGain reports. At the fixed point the task acceleration is the command.
struct HeldLoop {
  Eigen::VectorXd u, Xdd;
  double rho;
};

HeldLoop SolveHeldLoop(const RobotSetup& truth, const NullSpacePosture::Defaults& posture) {
  const testing::MovingState state(truth.robot);
  testing::SpatialOracle oracle(truth, state);
  const testing::ExactModel exact(truth, state);
  OperationalSpaceComputedTorque law("law", truth, DampedLeastSquares::Absolute(), posture);
  auto context = law.CreateDefaultContext();
  context->FixInput(law.input("Xdd_c"), testing::SomeCommand(truth.task.dimension()));
  context->FixInput(law.input("H"), exact.H());
  context->FixInput(law.input("V"), exact.dynamics.V_m);
  context->FixInput(law.input("q"), state.q);
  context->FixInput(law.input("v"), state.v);
  const int nb = exact.model.num_base_v(), n = exact.model.num_joints();
  auto torque = [&](const Eigen::VectorXd& xdd_s) {
    context->FixInput(law.input("xdd_s"), xdd_s);
    return Eigen::VectorXd(context->Eval(law.output("u")));
  };
  const Eigen::VectorXd a = torque(Eigen::VectorXd::Zero(nb));
  const Eigen::VectorXd c = oracle.Apply(Eigen::VectorXd::Zero(n)).xdd_s;
  Eigen::MatrixXd B(n, nb), D(nb, n);
  for (int j = 0; j < nb; ++j) B.col(j) = torque(Eigen::VectorXd::Unit(nb, j)) - a;
  for (int j = 0; j < n; ++j) D.col(j) = oracle.Apply(Eigen::VectorXd::Unit(n, j)).xdd_s - c;
  const Eigen::MatrixXd gain = D * B;
  const Eigen::VectorXd xdd_s =
      (Eigen::MatrixXd::Identity(nb, nb) - gain).partialPivLu().solve(c + D * a);
  HeldLoop loop{torque(xdd_s), {}, gain.eigenvalues().cwiseAbs().maxCoeff()};
  loop.Xdd = oracle.Apply(loop.u).Xdd;
  EXPECT_EQ(context->Eval(law.output("singular"))(0), 0.0);
  Eigen::MatrixXd H(nb + n, nb + n), J(truth.task.dimension(), nb + n);
  H << exact.dynamics.H_ss, exact.dynamics.H_sm, exact.dynamics.H_sm.transpose(),
      exact.dynamics.H_mm;
  J << exact.kinematics.J_s, exact.kinematics.J_m;
  EXPECT_NEAR(loop.rho, SpacecraftLoopGain::SpectralRadius(H, J, nb), 1e-9 * loop.rho);
  return loop;
}

TEST(OperationalSpaceComputedTorque, HeldLoopFixedPointIsTheCommandOnEts7AndARedundantArm) {
  for (const RobotSetup& truth : {testing::Ets7(), testing::Planar3()}) {
    const Eigen::VectorXd Xdd_c = testing::SomeCommand(truth.task.dimension());
    const HeldLoop loop = SolveHeldLoop(truth, {});
    EXPECT_LT((loop.Xdd - Xdd_c).norm(), 1e-9 * Xdd_c.norm())
        << truth.robot.num_joints() << " joints, rho(G) " << loop.rho;
  }
  const RobotSetup arm = testing::Planar3();
  const HeldLoop plain = SolveHeldLoop(arm, {});
  const HeldLoop posture = SolveHeldLoop(arm, {5.0, 2.0, Eigen::VectorXd::Zero(3)});
  EXPECT_LT((posture.Xdd - plain.Xdd).norm(), 1e-9 * plain.Xdd.norm());
  EXPECT_GT((posture.u - plain.u).norm(), 1e-3 * plain.u.norm());  // the term acts
}

TEST(OperationalSpaceComputedTorque, RejectsAnArmWithFewerJointsThanTaskRows) {
  RobotSetup setup = PlanarSetup(PaperRobot(0.0));
  setup.task.kind = TaskKind::kPosition;  // k = 3 > n = 2
  try {
    OperationalSpaceComputedTorque("law", setup);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("OperationalSpaceComputedTorque 'law'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("3 rows"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the arm has 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace iac
