#include "blocks/control/extended_operational_space_computed_torque.h"

#include <gtest/gtest.h>
#include <cmath>

#include <Eigen/Dense>

#include "blocks/control/operational_space_computed_torque.h"
#include "blocks/estimation/nominal_model.h"
#include "plant/model/planar_setup.h"
#include "plant/model/reduced_dynamics.h"
#include "plant/model/task_kinematics.h"
#include "plant/simbody/simbody_model.h"
#include "tests/blocks/robot_test_state.h"
#include "tests/blocks/spatial_law_rig.h"

namespace iac {
namespace {

using testing::PaperRobot;
using testing::PlantOracle;
using testing::TestQ;
using testing::TestV;

// Xdd of the true plant under u (eq. 48).
Eigen::Vector2d EndEffectorAcceleration(const RobotParameters& truth, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const Eigen::VectorXd& u) {
  PlantOracle oracle(truth, q, v);
  Eigen::VectorXd qdd, xdd_s;
  oracle.Accelerations(u, &qdd, &xdd_s);
  SimbodyModel model(PlanarSetup(truth));
  DynamicsModelData model_data = model.MakeData();
  TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  model.CalcTaskKinematics(model_data, q, v, &kin);
  return kin.J_s * xdd_s + kin.J_m * qdd + kin.bias;
}

TEST(ExtendedOperationalSpaceComputedTorque,
     ExactEstimatesGiveTheCommandedAccelerationWithNoDelay) {
  for (double payload : {0.0, 200.0}) {
    const RobotParameters truth = PaperRobot(payload);
    NominalModel model("model", PlanarSetup(truth));
    const Eigen::Vector2d Xdd_c(0.3, -0.7);
    // Composed form: exact M, b, M_s, b_s (the rows of z = [qdd_m; xdd_s]).
    ExtendedOperationalSpaceComputedTorque law("law", PlanarSetup(truth));
    auto context = law.CreateDefaultContext();
    context->FixInput(law.input("Xdd_c"), Xdd_c);
    context->FixInput(law.input("xbar"), JointAndBaseEstimate(model.model(), TestQ(), TestV()));
    context->FixInput(law.input("q"), TestQ());
    context->FixInput(law.input("v"), TestV());
    const Eigen::VectorXd u = context->Eval(law.output("u"));
    EXPECT_LT((EndEffectorAcceleration(truth, TestQ(), TestV(), u) - Xdd_c).norm(), 1e-8)
        << "payload " << payload;
    EXPECT_EQ(context->Eval(law.output("singular"))(0), 0.0) << "payload " << payload;
    // Direct form: exact A, d (the rows of z = Xdd) give the same torque.
    ExtendedOperationalSpaceComputedTorque direct("direct", 2, 2);
    auto direct_context = direct.CreateDefaultContext();
    direct_context->FixInput(direct.input("Xdd_c"), Xdd_c);
    direct_context->FixInput(direct.input("xbar"), TaskEstimate(model.model(), TestQ(), TestV()));
    EXPECT_LT((direct_context->Eval(direct.output("u")) - u).norm(), 1e-9 * u.norm());
    EXPECT_EQ(direct_context->Eval(direct.output("singular"))(0), 0.0);
  }
}

TEST(ExtendedOperationalSpaceComputedTorque, IsTheFixedPointOfTheHeldLaw) {
  // The extended torque is what eq. (51) converges to (at the rate of rho(G)) when fed
  // the spacecraft acceleration it causes.
  const RobotParameters truth = PaperRobot(200.0);
  NominalModel model("model", PlanarSetup(truth));
  ExtendedOperationalSpaceComputedTorque law("law", PlanarSetup(truth));
  auto context = law.CreateDefaultContext();
  const Eigen::Vector2d Xdd_c(-0.2, 0.5);
  context->FixInput(law.input("Xdd_c"), Xdd_c);
  context->FixInput(law.input("xbar"), JointAndBaseEstimate(model.model(), TestQ(), TestV()));
  context->FixInput(law.input("q"), TestQ());
  context->FixInput(law.input("v"), TestV());
  const Eigen::VectorXd u = context->Eval(law.output("u"));
  PlantOracle oracle(truth, TestQ(), TestV());
  Eigen::VectorXd qdd, xdd_s;
  oracle.Accelerations(u, &qdd, &xdd_s);
  OperationalSpaceComputedTorque held("held", PlanarSetup(truth));
  auto held_context = held.CreateDefaultContext();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  DynamicsModelData data = held.model().MakeData();
  held.model().CalcReducedDynamics(data, TestQ(), TestV(), &d);
  held_context->FixInput(held.input("Xdd_c"), Xdd_c);
  held_context->FixInput(held.input("H"), Eigen::VectorXd(d.H_m.reshaped()));
  held_context->FixInput(held.input("V"), d.V_m);
  held_context->FixInput(held.input("q"), TestQ());
  held_context->FixInput(held.input("v"), TestV());
  held_context->FixInput(held.input("xdd_s"), xdd_s);
  EXPECT_LT((held_context->Eval(held.output("u")) - u).norm(), 1e-9 * u.norm());
}

TEST(ExtendedOperationalSpaceComputedTorque, TaskModelAndSingularity) {
  const RobotParameters truth = PaperRobot(200.0);
  NominalModel model("model", PlanarSetup(truth));
  ExtendedOperationalSpaceComputedTorque law("law", PlanarSetup(truth));
  Eigen::MatrixXd A;
  Eigen::VectorXd d;
  law.CalcTaskModel(JointAndBaseEstimate(model.model(), TestQ(), TestV()), TestQ(), TestV(), &A,
                    &d);
  Eigen::MatrixXd A_direct;
  Eigen::VectorXd d_direct;
  ExtendedOperationalSpaceComputedTorque("direct", 2, 2)
      .CalcTaskModel(TaskEstimate(model.model(), TestQ(), TestV()), Eigen::VectorXd(),
                     Eigen::VectorXd(), &A_direct, &d_direct);
  EXPECT_LT((A - A_direct).norm(), 1e-12 * A.norm());
  EXPECT_LT((d - d_direct).norm(), 1e-12 * (1 + d.norm()));
  // Unlike J_m, A is not singular at the stretched arm (the base recoils, so the tip can
  // still be accelerated along the arm): s_min(A) / s_max(A) stays ~0.03 at elbow 1e-5 rad
  // while J_m's is 2e-6. A rank-deficient estimate of A is damped, flagged and bounded.
  {
    const Eigen::VectorXd q = TestQ(1e-5);
    auto context = law.CreateDefaultContext();
    context->FixInput(law.input("Xdd_c"), Eigen::Vector2d(0.3, -0.7));
    context->FixInput(law.input("xbar"), JointAndBaseEstimate(model.model(), q, TestV()));
    context->FixInput(law.input("q"), q);
    context->FixInput(law.input("v"), TestV());
    EXPECT_EQ(context->Eval(law.output("singular"))(0), 0.0);
  }
  ExtendedOperationalSpaceComputedTorque direct("direct", 2, 2);
  auto context = direct.CreateDefaultContext();
  Eigen::VectorXd xbar(6);
  xbar << 1e-3, 2e-3, 0.1, 0.5e-3, 1e-3 * (1 + 1e-7), -0.2;  // rows [a_1 | d_1], [a_2 | d_2]
  context->FixInput(direct.input("Xdd_c"), Eigen::Vector2d(0.3, -0.7));
  context->FixInput(direct.input("xbar"), xbar);
  EXPECT_EQ(context->Eval(direct.output("singular"))(0), 1.0);
  const Eigen::VectorXd u = context->Eval(direct.output("u"));
  // lambda ~ 1e-2 s_max: |u| <= |r| / (2 lambda) instead of ~1e7 |r| / s_max.
  const double s_max = std::sqrt(5.0) * std::sqrt(1.25) * 1e-3;
  EXPECT_LT(u.norm(), Eigen::Vector2d(0.2, -0.5).norm() / (2 * 0.9e-2 * s_max));
  EXPECT_THROW(law.CalcTaskModel(Eigen::VectorXd::Zero(3), TestQ(), TestV(), &A, &d),
               std::invalid_argument);
}

TEST(ExtendedOperationalSpaceComputedTorque, Ports) {
  ExtendedOperationalSpaceComputedTorque composed("law", PlanarSetup(PaperRobot(0.0)));
  EXPECT_EQ(composed.input("xbar").size(), 15);
  EXPECT_EQ(composed.input("q").size(), 5);
  ExtendedOperationalSpaceComputedTorque direct("direct", 2, 2);
  EXPECT_TRUE(direct.is_direct());
  EXPECT_EQ(direct.num_inputs(), 2);
  EXPECT_EQ(direct.input("xbar").size(), 6);
  EXPECT_EQ(direct.output("u").size(), 2);
}

// ETS-VII's A = J* M has cond ~3500 (light wrist, heavy shoulder): damp only far below.
const DampedLeastSquares kFineDamping{1e-6, 1e-5};

// The task acceleration the true robot reaches under the extended law with exact estimates,
// composed (z = [qdd_m; xdd_s]) or direct (z = Xdd); sets *u.
Eigen::VectorXd ExtendedTaskAcceleration(const RobotSetup& truth, bool direct,
                                         const NullSpacePosture::Defaults& posture,
                                         Eigen::VectorXd* u) {
  const testing::MovingState state(truth.robot);
  testing::SpatialOracle oracle(truth, state);
  NominalModel model("model", truth);
  const int n = truth.robot.num_joints(), k = truth.task.dimension();
  const int nb = truth.robot.num_v() - n;
  auto law = direct ? std::make_unique<ExtendedOperationalSpaceComputedTorque>(
                          "law", n, k, kFineDamping, posture)
                    : std::make_unique<ExtendedOperationalSpaceComputedTorque>(
                          "law", truth, kFineDamping, posture);
  auto context = law->CreateDefaultContext();
  context->FixInput(law->input("Xdd_c"), testing::SomeCommand(k));
  if (direct) {
    context->FixInput(law->input("xbar"), TaskEstimate(model.model(), state.q, state.v));
    if (n > k) {
      context->FixInput(law->input("q_m"), state.q.tail(n));
      context->FixInput(law->input("qd_m"), state.v.tail(n));
    }
  } else {
    context->FixInput(law->input("xbar"), JointAndBaseEstimate(model.model(), state.q, state.v));
    context->FixInput(law->input("q"), state.q);
    context->FixInput(law->input("v"), state.v);
  }
  *u = context->Eval(law->output("u"));
  EXPECT_EQ(context->Eval(law->output("singular"))(0), 0.0) << "nb " << nb;
  return oracle.Apply(*u).Xdd;
}

TEST(ExtendedOperationalSpaceComputedTorque, ExactEstimatesGiveTheCommandOnEts7AndARedundantArm) {
  for (const RobotSetup& truth : {testing::Ets7(), testing::Planar3()}) {
    const Eigen::VectorXd Xdd_c = testing::SomeCommand(truth.task.dimension());
    for (bool direct : {false, true}) {
      Eigen::VectorXd u;
      EXPECT_LT((ExtendedTaskAcceleration(truth, direct, {}, &u) - Xdd_c).norm(),
                1e-9 * Xdd_c.norm())
          << truth.robot.num_joints() << " joints, direct " << direct;
    }
  }
}

TEST(ExtendedOperationalSpaceComputedTorque, NullSpacePostureLeavesTheTaskAccelerationUnchanged) {
  const RobotSetup arm = testing::Planar3();
  for (bool direct : {false, true}) {
    Eigen::VectorXd u_plain, u_posture;
    const Eigen::VectorXd Xdd_plain = ExtendedTaskAcceleration(arm, direct, {}, &u_plain);
    const Eigen::VectorXd Xdd_posture =
        ExtendedTaskAcceleration(arm, direct, {5.0, 2.0, Eigen::VectorXd::Zero(3)}, &u_posture);
    EXPECT_LT((Xdd_posture - Xdd_plain).norm(), 1e-9 * Xdd_plain.norm()) << direct;
    EXPECT_GT((u_posture - u_plain).norm(), 1e-3 * u_plain.norm()) << direct;  // it acts
  }
}

}  // namespace
}  // namespace iac
