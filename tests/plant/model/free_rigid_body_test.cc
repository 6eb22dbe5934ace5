#include "plant/model/free_rigid_body.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "plant/model/coordinates.h"
#include "plant/mujoco/mujoco_model.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/relative_error.h"

namespace iac {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector7d = Eigen::Matrix<double, 7, 1>;

using testing::RelativeError;

// Tumbling debris: its centre of mass off its frame's origin, a full inertia.
Payload Debris() {
  Payload debris;
  debris.name = "debris";
  debris.mass_properties.mass = 30.0;
  debris.mass_properties.center_of_mass = Eigen::Vector3d(0.2, -0.1, 0.3);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.7, 1.1).normalized()).toRotationMatrix();
  const Eigen::Matrix3d inertia = R * Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal() * R.transpose();
  debris.mass_properties.inertia = 0.5 * (inertia + inertia.transpose());
  return debris;
}

struct BodyState {
  Vector7d pose;
  Vector6d twist;
};

BodyState RandomBodyState(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  BodyState s;
  for (int i = 0; i < 7; ++i) s.pose[i] = normal(rng);
  for (int i = 0; i < 6; ++i) s.twist[i] = normal(rng);
  s.pose.head<4>().normalize();
  return s;
}

TEST(FreeRigidBody, DerivativesAreMujocosFreeBody) {
  // MuJoCo's free body beside a robot at rest: the same convention (plant/mujoco/mujoco_model.h).
  const RobotModel ets7 = LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/ets7.urdf");
  const MujocoModel mujoco(ets7, {}, {Debris()});
  MujocoModelData mujoco_data = mujoco.MakeData();
  const FreeRigidBody body(Debris().mass_properties, false);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const BodyState s = RandomBodyState(rng);
    Eigen::VectorXd q(20), v = Eigen::VectorXd::Zero(18), vdot(18);
    q << ets7.DefaultQ(), s.pose;
    v.tail<6>() = s.twist;
    mujoco.CalcAcceleration(mujoco_data, q, v, Eigen::VectorXd::Zero(6), vdot);
    Eigen::VectorXd pose_dot(7), twist_dot(6);
    body.CalcDerivatives(s.pose, s.twist, pose_dot, twist_dot);
    EXPECT_LT(RelativeError(twist_dot, vdot.tail<6>()), 1e-12) << trial;
    // d(quaternion)/dt = 0.5 [0; w] * quaternion, and the origin moves with v.
    const Eigen::Quaterniond w(0.0, s.twist[0], s.twist[1], s.twist[2]);
    const Eigen::Vector4d rate = 0.5 * WxyzFromQuaternion(w * QuaternionFromWxyz(s.pose.head<4>()));
    EXPECT_LT(RelativeError(pose_dot.head<4>(), rate), 1e-15) << trial;
    EXPECT_EQ(pose_dot.tail<3>(), s.twist.tail<3>());
    // Its energy and momentum, MuJoCo's (about W's origin there).
    EXPECT_NEAR(body.CalcKineticEnergy(s.pose, s.twist),
                mujoco.CalcKineticEnergy(mujoco_data, q, v),
                1e-13 * mujoco.CalcKineticEnergy(mujoco_data, q, v));
    const SystemMomentum h = body.CalcMomentum(s.pose, s.twist);
    Vector6d about_origin;
    about_origin << h.angular + h.center_of_mass.cross(h.linear), h.linear;
    EXPECT_LT(RelativeError(about_origin, mujoco.CalcMomentum(mujoco_data, q, v)), 1e-13) << trial;
  }
}

// RK4 at `dt` for `steps` steps.
BodyState Integrate(const FreeRigidBody& body, BodyState s, double dt, int steps) {
  const auto f = [&](const BodyState& x) {
    Eigen::VectorXd pose_dot(7), twist_dot(6);
    body.CalcDerivatives(x.pose, x.twist, pose_dot, twist_dot);
    return BodyState{pose_dot, twist_dot};
  };
  const auto plus = [](const BodyState& x, double h, const BodyState& d) {
    return BodyState{x.pose + h * d.pose, x.twist + h * d.twist};
  };
  for (int i = 0; i < steps; ++i) {
    const BodyState k1 = f(s), k2 = f(plus(s, dt / 2, k1)), k3 = f(plus(s, dt / 2, k2)),
                    k4 = f(plus(s, dt, k3));
    s.pose += dt / 6 * (k1.pose + 2 * k2.pose + 2 * k3.pose + k4.pose);
    s.twist += dt / 6 * (k1.twist + 2 * k2.twist + 2 * k3.twist + k4.twist);
  }
  return s;
}

TEST(FreeRigidBody, TumblingConservesMomentumAndEnergy) {
  const FreeRigidBody body(Debris().mass_properties, false);
  std::mt19937 rng(5);
  const BodyState start = RandomBodyState(rng);
  const BodyState end = Integrate(body, start, 1e-3, 10000);
  const SystemMomentum h0 = body.CalcMomentum(start.pose, start.twist);
  const SystemMomentum h1 = body.CalcMomentum(end.pose, end.twist);
  EXPECT_LT(RelativeError(h1.angular, h0.angular), 1e-9);
  EXPECT_LT(RelativeError(h1.linear, h0.linear), 1e-12);
  EXPECT_LT(RelativeError(h1.center_of_mass, h0.center_of_mass + 10.0 * h0.linear / 30.0), 1e-11);
  EXPECT_NEAR(body.CalcKineticEnergy(end.pose, end.twist),
              body.CalcKineticEnergy(start.pose, start.twist),
              1e-9 * body.CalcKineticEnergy(start.pose, start.twist));
  EXPECT_GT((end.twist.head<3>() - start.twist.head<3>()).norm(), 0.1);  // it does tumble
}

TEST(FreeRigidBody, APlanarBodyTurnsAtAConstantRate) {
  const FreeRigidBody body(Debris().mass_properties, true);
  BodyState s;
  s.pose << std::cos(0.2), 0.0, 0.0, std::sin(0.2), 1.0, -2.0, 0.5;
  s.twist << 0.0, 0.0, 1.3, 0.4, -0.2, 0.0;
  Eigen::VectorXd pose_dot(7), twist_dot(6);
  body.CalcDerivatives(s.pose, s.twist, pose_dot, twist_dot);
  EXPECT_EQ(twist_dot.head<3>(), Eigen::Vector3d::Zero());
  EXPECT_EQ(twist_dot[5], 0.0);  // in the plane
  // Its centre of mass flies straight: a_origin = -w x (w x r).
  const Eigen::Matrix3d R = QuaternionFromWxyz(s.pose.head<4>()).toRotationMatrix();
  const Eigen::Vector3d w = s.twist.head<3>(), r = R * Debris().mass_properties.center_of_mass;
  EXPECT_LT(RelativeError(twist_dot.tail<3>(), -w.cross(w.cross(r))), 1e-15);
  const BodyState end = Integrate(body, s, 1e-3, 2000);
  EXPECT_EQ(end.twist.head<3>(), s.twist.head<3>());
  EXPECT_LT(RelativeError(body.CalcMomentum(end.pose, end.twist).linear,
                          body.CalcMomentum(s.pose, s.twist).linear),
            1e-12);
}

}  // namespace
}  // namespace iac
