#include "blocks/control/joint_space_computed_torque.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "plant/model/reduced_dynamics.h"
#include "plant/simbody/simbody_model.h"
#include "tests/blocks/robot_test_state.h"
#include "tests/blocks/spatial_law_rig.h"

#include "plant/model/planar_setup.h"

namespace iac {
namespace {

using testing::PaperRobot;
using testing::PlantOracle;
using testing::TestQ;
using testing::TestV;

TEST(JointSpaceComputedTorque, ComputesEq4) {
  JointSpaceComputedTorque law("law", Eigen::Vector2d(4.0, 9.0), Eigen::Vector2d(2.0, 6.0));
  auto context = law.CreateDefaultContext();
  const Eigen::Matrix2d H =
      (Eigen::Matrix2d() << 3.0, 1.0, 0.5, 2.0).finished();  // row-major on the port
  const Eigen::Vector2d V(0.2, -0.1), q(1.0, 2.0), v(0.1, 0.2), q_d(1.1, 1.8), v_d(0.0, 0.3),
      qdd_d(0.5, -0.5);
  context->FixInput(law.input("q"), q);
  context->FixInput(law.input("v"), v);
  context->FixInput(law.input("q_d"), q_d);
  context->FixInput(law.input("v_d"), v_d);
  context->FixInput(law.input("qdd_d"), qdd_d);
  context->FixInput(law.input("H"), Eigen::VectorXd(H.reshaped()));
  context->FixInput(law.input("V"), V);
  const Eigen::Vector2d qdd_c = qdd_d - Eigen::Vector2d(2.0, 6.0).cwiseProduct(v - v_d) -
                                Eigen::Vector2d(4.0, 9.0).cwiseProduct(q - q_d);
  EXPECT_LT((context->Eval(law.output("u")) - (H * qdd_c + V)).norm(), 1e-14);
}

TEST(JointSpaceComputedTorque, ExactModelGivesTheCommandedJointAccelerationOnThePlant) {
  // Hbar = H_m, Vbar = V_m of eq. (46) from the plant/ model; the true (Simbody) plant
  // then moves its joints with qdd_m = qdd_c: eq. (4) linearizes the reduced dynamics.
  for (double payload : {0.0, 200.0}) {
    const RobotParameters truth = PaperRobot(payload);
    SimbodyModel model(PlanarSetup(truth));
    DynamicsModelData model_data = model.MakeData();
    ReducedDynamics d = ReducedDynamics::Sized(3, 2);
    model.CalcReducedDynamics(model_data, TestQ(), TestV(), &d);
    JointSpaceComputedTorque law("law", 2);  // k_p = k_v = 4
    auto context = law.CreateDefaultContext();
    const Eigen::Vector2d q = TestQ().tail(2), v = TestV().tail(2);
    const Eigen::Vector2d q_d = q + Eigen::Vector2d(0.05, -0.1), v_d(0.3, 0.1), qdd_d(-0.4, 0.9);
    context->FixInput(law.input("q"), q);
    context->FixInput(law.input("v"), v);
    context->FixInput(law.input("q_d"), q_d);
    context->FixInput(law.input("v_d"), v_d);
    context->FixInput(law.input("qdd_d"), qdd_d);
    context->FixInput(law.input("H"), Eigen::VectorXd(d.H_m.reshaped()));
    context->FixInput(law.input("V"), d.V_m);
    const Eigen::Vector2d qdd_c = qdd_d - 4.0 * (v - v_d) - 4.0 * (q - q_d);
    PlantOracle oracle(truth, TestQ(), TestV());
    Eigen::VectorXd qdd, xdd_s;
    oracle.Accelerations(context->Eval(law.output("u")), &qdd, &xdd_s);
    EXPECT_LT((qdd - qdd_c).norm(), 1e-9 * (1.0 + qdd_c.norm())) << "payload " << payload;
  }
}

TEST(JointSpaceComputedTorque, ExactModelGivesTheCommandOnEts7AndARedundantArm) {
  // Eq. (4) with the reduced H_m, V_m of a free 6-dof base (ETS-VII with its 410 kg target)
  // and of the 3-joint planar arm.
  for (const RobotSetup& truth : {testing::Ets7(), testing::Planar3()}) {
    const testing::MovingState state(truth.robot);
    const testing::ExactModel exact(truth, state);
    const int n = truth.robot.num_joints();
    JointSpaceComputedTorque law("law", n);  // k_p = k_v = 4
    auto context = law.CreateDefaultContext();
    const Eigen::VectorXd q = state.q.tail(n), v = state.v.tail(n);
    const Eigen::VectorXd q_d = q + Eigen::VectorXd::LinSpaced(n, 0.05, -0.1);
    const Eigen::VectorXd v_d = Eigen::VectorXd::LinSpaced(n, 0.3, 0.1);
    const Eigen::VectorXd qdd_d = Eigen::VectorXd::LinSpaced(n, -0.4, 0.9);
    context->FixInput(law.input("q"), q);
    context->FixInput(law.input("v"), v);
    context->FixInput(law.input("q_d"), q_d);
    context->FixInput(law.input("v_d"), v_d);
    context->FixInput(law.input("qdd_d"), qdd_d);
    context->FixInput(law.input("H"), exact.H());  // symmetric: either storage order
    context->FixInput(law.input("V"), exact.dynamics.V_m);
    const Eigen::VectorXd qdd_c = qdd_d - 4.0 * (v - v_d) - 4.0 * (q - q_d);
    testing::SpatialOracle oracle(truth, state);
    const Eigen::VectorXd qdd = oracle.Apply(context->Eval(law.output("u"))).qdd_m;
    EXPECT_LT((qdd - qdd_c).norm(), 1e-9 * (1.0 + qdd_c.norm())) << n << " joints";
  }
}

TEST(JointSpaceComputedTorque, Validation) {
  EXPECT_THAT(
      [] { JointSpaceComputedTorque("jct", Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)); },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'jct'")));
  JointSpaceComputedTorque law("law", 3);
  EXPECT_EQ(law.input("H").size(), 9);
  EXPECT_EQ(law.output("u").size(), 3);
}

}  // namespace
}  // namespace iac
