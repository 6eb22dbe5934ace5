#include "plant/mujoco/mujoco_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <stdexcept>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "plant/simbody/simbody_model.h"
#include "plant/simbody/simbody_plant.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/allocation_count.h"

#include "plant/model/planar_setup.h"
#include "tests/relative_error.h"

namespace iac {
namespace {

using ::testing::HasSubstr;
using Vector6d = Eigen::Matrix<double, 6, 1>;

std::string RobotPath(const std::string& name) {
  return std::string(IAC_SOURCE_DIR) + "/robots/" + name;
}

using testing::RelativeError;

// Prints the worst relative error of a test when it ends (for the README's agreement table).
class WorstError {
 public:
  explicit WorstError(std::string what) : what_(std::move(what)) {}
  ~WorstError() { std::cout << "[ measured ] " << what_ << ": " << worst_ << "\n"; }
  double operator()(double error) {
    worst_ = std::max(worst_, error);
    return error;
  }

 private:
  std::string what_;
  double worst_ = 0.0;
};

Eigen::Vector4d RandomQuaternion(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector4d wxyz(normal(rng), normal(rng), normal(rng), normal(rng));
  return wxyz.normalized();
}

Eigen::VectorXd Uniform(int size, double bound, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-bound, bound);
  Eigen::VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = uniform(rng);
  return x;
}

// A random configuration of `model`: unit quaternions in every free block (the robot's kFree
// base at q[0], then each free body after the robot's num_robot_q coordinates), positions
// and angles in [-2, 2].
Eigen::VectorXd RandomQ(const MujocoModel& model, BaseKind base, int num_robot_q,
                        std::mt19937& rng) {
  Eigen::VectorXd q = Uniform(model.num_q(), 2.0, rng);
  if (base == BaseKind::kFree) q.head<4>() = RandomQuaternion(rng);
  for (int k = num_robot_q; k < model.num_q(); k += 7) q.segment<4>(k) = RandomQuaternion(rng);
  return q;
}

// robot with its base joined to the world by `kind` at `pose` instead (same bodies and joints).
RobotModel WithBase(const RobotModel& robot, BaseKind kind, const Eigen::Isometry3d& pose) {
  return RobotModel(kind, pose, robot.bodies(), robot.joints(), robot.frames(),
                    robot.end_effector_frame().name);
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& rpy, const Eigen::Vector3d& position) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = position;
  return X;
}

// A tumbling piece of debris: its centre of mass off its frame's origin, a full inertia.
Payload Debris(const std::string& name) {
  Payload debris;
  debris.name = name;
  debris.frame = "tool";
  debris.mass_properties.mass = 30.0;
  debris.mass_properties.center_of_mass = Eigen::Vector3d(0.2, -0.1, 0.3);
  const Eigen::Matrix3d R = Pose(Eigen::Vector3d(0.3, -0.7, 1.1), Eigen::Vector3d::Zero()).linear();
  const Eigen::Matrix3d inertia = R * Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal() * R.transpose();
  debris.mass_properties.inertia = 0.5 * (inertia + inertia.transpose());
  return debris;
}

// A payload held off the tool frame's origin, turned, with an offset centre of mass.
Payload HeldBox() {
  Payload box = Debris("box");
  box.pose = Pose(Eigen::Vector3d(0.1, 0.2, -0.4), Eigen::Vector3d(0.05, 0.1, -0.2));
  return box;
}

// ---------------------------------------------------------------- the model as compiled

TEST(MujocoModel, MassPropertiesAreCompiledUnchanged) {
  const RobotModel ets7 = LoadUrdfFile(RobotPath("ets7.urdf"));
  const MujocoModel model(ets7, {HeldBox()}, {Debris("debris")});
  MujocoModelData model_data = model.MakeData();
  WorstError worst("compiled mass properties vs RobotModel, max relative error");
  auto expect_same = [&](const std::string& name, const MassProperties& expected) {
    const MassProperties compiled = model.CompiledMassProperties(name);
    EXPECT_EQ(compiled.mass, expected.mass) << name;
    EXPECT_LT(worst(RelativeError(compiled.center_of_mass, expected.center_of_mass)), 1e-15)
        << name;
    EXPECT_LT(worst(RelativeError(compiled.inertia, expected.inertia)), 1e-14) << name;
  };
  for (const RobotBody& body : ets7.bodies()) expect_same(body.name, body.mass_properties);
  expect_same("box", HeldBox().mass_properties);
  expect_same("debris", Debris("debris").mass_properties);
}

TEST(MujocoModel, BodyPosesMatchRobotModelForEveryBaseKind) {
  const RobotModel ets7 = LoadUrdfFile(RobotPath("ets7.urdf"));
  const Eigen::Isometry3d X_W = Pose(Eigen::Vector3d(0.4, -0.3, 1.2), Eigen::Vector3d(1, 2, 3));
  std::mt19937 rng(3);
  WorstError worst("body poses vs RobotModel::BodyPoses, max error (m, rad)");
  for (const BaseKind kind : {BaseKind::kFree, BaseKind::kPlanar, BaseKind::kFixed}) {
    const RobotModel robot = WithBase(ets7, kind, X_W);
    const Payload box = HeldBox();
    const MujocoModel model(robot, {box}, {Debris("debris")});
    MujocoModelData model_data = model.MakeData();
    ASSERT_EQ(model.num_q(), robot.num_q() + 7) << BaseKindName(kind);
    ASSERT_EQ(model.num_v(), robot.num_v() + 6) << BaseKindName(kind);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = RandomQ(model, kind, robot.num_q(), rng);
      const std::vector<Eigen::Isometry3d> expected = robot.BodyPoses(q.head(robot.num_q()));
      auto expect_pose = [&](const std::string& name, const Eigen::Isometry3d& X) {
        const Eigen::Isometry3d actual = model.CalcBodyPose(model_data, q, name);
        EXPECT_LT(worst((actual.matrix() - X.matrix()).cwiseAbs().maxCoeff()), 1e-14)
            << BaseKindName(kind) << " " << name;
      };
      for (std::size_t i = 0; i < expected.size(); ++i) {
        expect_pose(robot.bodies()[i].name, expected[i]);
      }
      expect_pose("box", robot.FramePose(box.frame, q.head(robot.num_q())) * box.pose);
      Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
      X_WD.linear() = QuaternionFromWxyz(q.segment<4>(robot.num_q())).toRotationMatrix();
      X_WD.translation() = q.segment<3>(robot.num_q() + 4);
      expect_pose("debris", X_WD);
    }
  }
}

// ---------------------------------------------------------------- (a) against Simbody

class MujocoVsSimbody : public ::testing::TestWithParam<double> {};

TEST_P(MujocoVsSimbody, PaperRobotDynamicsMatchSimbodyModel) {
  const double payload_mass = GetParam();
  RobotParameters parameters = RobotParameters::Paper();
  parameters.payload_mass = payload_mass;
  const SimbodyModel simbody(PlanarSetup(parameters));
  DynamicsModelData simbody_data = simbody.MakeData();
  std::vector<Payload> held;
  if (payload_mass > 0.0) held.push_back(Payload::PointMass("payload", "tool", payload_mass));
  const MujocoModel mujoco(LoadUrdfFile(RobotPath("paper.urdf")), held);
  MujocoModelData mujoco_data = mujoco.MakeData();
  ASSERT_EQ(mujoco.num_v(), 5);
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  Eigen::MatrixXd H(5, 5), M(5, 5);
  Eigen::VectorXd V(5), c(5), vdot(5);
  WorstError worst_h("paper robot, payload " + NumberText(payload_mass) + " kg: M vs Simbody H");
  WorstError worst_v("paper robot, payload " + NumberText(payload_mass) + " kg: c vs Simbody V");
  WorstError worst_a("paper robot, payload " + NumberText(payload_mass) + " kg: vdot vs Simbody");
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = Uniform(5, M_PI, rng), v = Uniform(5, 1.5, rng);
    const Eigen::VectorXd u = Uniform(2, 50.0, rng);
    simbody.CalcReducedDynamics(simbody_data, q, v, &d);
    H << d.H_ss, d.H_sm, d.H_sm.transpose(), d.H_mm;
    V << d.V_s, d.V_mq;
    mujoco.CalcMassMatrix(mujoco_data, q, M);
    mujoco.CalcBias(mujoco_data, q, v, c);
    mujoco.CalcAcceleration(mujoco_data, q, v, u, vdot);
    EXPECT_LT(worst_h(RelativeError(M, H)), 1e-10) << "trial " << trial;
    EXPECT_LT(worst_v(RelativeError(c, V)), 1e-10) << "trial " << trial;
    Eigen::VectorXd force(5);
    force << 0.0, 0.0, 0.0, u;
    const Eigen::VectorXd expected = H.ldlt().solve(force - V);
    EXPECT_LT(worst_a(RelativeError(vdot, expected)), 1e-8) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(MujocoPayloads, MujocoVsSimbody, ::testing::Values(0.0, 200.0));

// ---------------------------------------------------------------- (b) free base: ETS-VII

// The robot's base rows of M v are [angular momentum about the base origin p_WB; linear
// momentum p] (in W): their conjugate velocities are [w_WB; v_WB]. About W's origin that is
// [L + p_WB x p; p], which zero gravity and internal torques conserve.
Vector6d MomentumFromMassMatrix(const MujocoModel& model, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v) {
  MujocoModelData model_data = model.MakeData();
  Eigen::MatrixXd M(model.num_v(), model.num_v());
  model.CalcMassMatrix(model_data, q, M);
  const Vector6d base_rows = (M * v).head<6>();
  Vector6d h;
  h << base_rows.head<3>() + Eigen::Vector3d(q.segment<3>(4)).cross(base_rows.tail<3>()),
      base_rows.tail<3>();
  return h;
}

// The state at t + dt, to first order (q advanced at constant v, v by vdot dt).
struct State {
  Eigen::VectorXd q, v;
};
State Advanced(const MujocoModel& model, const State& s, const Eigen::VectorXd& vdot, double dt) {
  MujocoModelData model_data = model.MakeData();
  State next{Eigen::VectorXd(s.q.size()), s.v + dt * vdot};
  model.IntegrateQ(model_data, s.q, s.v, dt, next.q);
  return next;
}

// d/dt f(state(t)) at t = 0 by central differences D(h) over the advanced states, Richardson
// extrapolated: the advanced states are analytic in h, so D(h) is even in h and
// (4 D(h) - D(2 h)) / 3 = f' + O(h^4) (a plain D(1e-5) is limited to ~3e-9 by O(h^2) terms
// and rounding).
template <typename Function>
Eigen::VectorXd Rate(const MujocoModel& model, const State& s, const Eigen::VectorXd& vdot,
                     Function f) {
  constexpr double kStep = 1e-3;  // s
  auto difference = [&](double h) -> Eigen::VectorXd {
    return (f(Advanced(model, s, vdot, h)) - f(Advanced(model, s, vdot, -h))) / (2 * h);
  };
  return (4 * difference(kStep) - difference(2 * kStep)) / 3;
}

TEST(MujocoModel, FreeBaseConservesMomentumAndKeepsThePowerBalance) {
  const MujocoModel model(LoadUrdfFile(RobotPath("ets7.urdf")), {HeldBox()});
  MujocoModelData model_data = model.MakeData();
  ASSERT_EQ(model.num_q(), 13);
  ASSERT_EQ(model.num_v(), 12);
  std::mt19937 rng(5);
  WorstError worst_m("ETS-VII: M vdot + c vs [0; u]");
  WorstError worst_p("ETS-VII: M v base rows vs mj_subtreeVel momentum");
  WorstError worst_dp("ETS-VII: |d/dt momentum| / |u|");
  WorstError worst_e("ETS-VII: |d/dt KE - u . v_joints| / sum |u_i v_i|");
  for (int trial = 0; trial < 10; ++trial) {
    const State s{RandomQ(model, BaseKind::kFree, 13, rng), Uniform(12, 0.5, rng)};
    const Eigen::VectorXd u = Uniform(6, 50.0, rng);
    Eigen::VectorXd vdot(12), c(12);
    Eigen::MatrixXd M(12, 12);
    model.CalcAcceleration(model_data, s.q, s.v, u, vdot);
    model.CalcMassMatrix(model_data, s.q, M);
    model.CalcBias(model_data, s.q, s.v, c);
    Eigen::VectorXd force = Eigen::VectorXd::Zero(12);
    force.tail<6>() = u;
    EXPECT_LT(worst_m(RelativeError(M * vdot + c, force)), 1e-12) << "trial " << trial;

    auto momentum = [&](const State& x) -> Eigen::VectorXd {
      return MomentumFromMassMatrix(model, x.q, x.v);
    };
    EXPECT_LT(worst_p(RelativeError(momentum(s), model.CalcMomentum(model_data, s.q, s.v))), 1e-12);
    EXPECT_LT(worst_dp(Rate(model, s, vdot, momentum).norm() / u.norm()), 1e-9)
        << "trial " << trial;
    auto energy = [&](const State& x) -> Eigen::VectorXd {
      return Eigen::VectorXd::Constant(1, model.CalcKineticEnergy(model_data, x.q, x.v));
    };
    const double power = u.dot(s.v.tail<6>());
    const double scale = u.cwiseProduct(s.v.tail<6>()).cwiseAbs().sum();
    EXPECT_LT(worst_e(std::abs(Rate(model, s, vdot, energy)[0] - power) / scale), 1e-9)
        << "trial " << trial;
  }
}

// MuJoCo's freejoint qvel is [v of the body ORIGIN in W; w in the BODY frame]: checked through
// mj_integratePos (a finite motion at constant qvel: the origin moves by dt v_WB, the
// attitude turns by exp(dt w_W) in W, the same as exp(dt w_B) in B), and through the
// kinetic energy and momentum of a free body whose centre of mass is off its origin.
TEST(MujocoModel, FreejointVelocitiesAreOriginVelocityAndBodyRate) {
  const Payload debris = Debris("debris");
  const MujocoModel model(LoadUrdfFile(RobotPath("ets7.urdf")), {}, {debris});
  MujocoModelData model_data = model.MakeData();
  std::mt19937 rng(8);
  WorstError worst("freejoint semantics (integration, energy, momentum), max relative error");
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomQ(model, BaseKind::kFree, 13, rng);
    Eigen::VectorXd v = Uniform(18, 0.8, rng);
    constexpr double kDt = 1e-6;
    Eigen::VectorXd q_next(20);
    model.IntegrateQ(model_data, q, v, kDt, q_next);
    for (const int block : {0, 13}) {  // the base, the debris
      const int vb = block == 0 ? 0 : 12;
      const Eigen::Vector3d w = v.segment<3>(vb);
      const Eigen::Matrix3d expected =
          Eigen::AngleAxisd(w.norm() * kDt, w.normalized()).toRotationMatrix() *
          QuaternionFromWxyz(q.segment<4>(block)).toRotationMatrix();
      const Eigen::Matrix3d actual =
          QuaternionFromWxyz(q_next.segment<4>(block)).toRotationMatrix();
      EXPECT_LT(worst(RelativeError(actual, expected)), 1e-14) << "block " << block;
      const Eigen::Vector3d p = q.segment<3>(block + 4) + kDt * v.segment<3>(vb + 3);
      EXPECT_LT(worst(RelativeError(q_next.segment<3>(block + 4), p)), 1e-15);
    }
    EXPECT_LT(worst(RelativeError(q_next.segment<6>(7), q.segment<6>(7) + kDt * v.segment<6>(6))),
              1e-15);

    // The robot at rest: the energy and momentum are the debris's, by Newton and Euler.
    v.head<12>().setZero();
    const Eigen::Matrix3d R = QuaternionFromWxyz(q.segment<4>(13)).toRotationMatrix();
    const Eigen::Vector3d w = v.segment<3>(12), r = R * debris.mass_properties.center_of_mass;
    const Eigen::Vector3d v_c = v.segment<3>(15) + w.cross(r);
    const Eigen::Matrix3d I_W = R * debris.mass_properties.inertia * R.transpose();
    const double m = debris.mass_properties.mass;
    const double energy = 0.5 * m * v_c.squaredNorm() + 0.5 * w.dot(I_W * w);
    EXPECT_LT(worst(std::abs(model.CalcKineticEnergy(model_data, q, v) - energy) / energy), 1e-14);
    Vector6d h;
    h << (q.segment<3>(17) + r).cross(m * v_c) + I_W * w, m * v_c;
    EXPECT_LT(worst(RelativeError(model.CalcMomentum(model_data, q, v), h)), 1e-14);
  }
}

// ---------------------------------------------------------------- (c) free base in the plane

TEST(MujocoModel, PaperRobotOnAFreeBaseMovesAsOnThePlanarOne) {
  const RobotModel planar_robot = LoadUrdfFile(RobotPath("paper.urdf"));
  const RobotModel free_robot =
      WithBase(planar_robot, BaseKind::kFree, Eigen::Isometry3d::Identity());
  const std::vector<Payload> held{Payload::PointMass("payload", "tool", 200.0)};
  const MujocoModel planar(planar_robot, held), free(free_robot, held);
  MujocoModelData planar_data = planar.MakeData();
  MujocoModelData free_data = free.MakeData();
  ASSERT_EQ(free.num_v(), 8);
  std::mt19937 rng(13);
  WorstError worst("paper robot free vs planar base: vdot");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = Uniform(5, M_PI, rng), v = Uniform(5, 1.5, rng);
    const Eigen::VectorXd u = Uniform(2, 50.0, rng);
    Eigen::VectorXd q_free(9), v_free(8), vdot(5), vdot_free(8), expected(8);
    q_free << std::cos(q[0] / 2), 0.0, 0.0, std::sin(q[0] / 2), q[1], q[2], 0.0, q.tail<2>();
    v_free << 0.0, 0.0, v[0], v[1], v[2], 0.0, v.tail<2>();
    planar.CalcAcceleration(planar_data, q, v, u, vdot);
    free.CalcAcceleration(free_data, q_free, v_free, u, vdot_free);
    expected << 0.0, 0.0, vdot[0], vdot[1], vdot[2], 0.0, vdot.tail<2>();
    EXPECT_LT(worst(RelativeError(vdot_free, expected)), 1e-10) << "trial " << trial;
  }
}

// ---------------------------------------------------------------- (d) a free body

TEST(MujocoModel, FreeBodyTumblesTorqueFreeAndLeavesTheRobotAlone) {
  const RobotModel ets7 = LoadUrdfFile(RobotPath("ets7.urdf"));
  const Payload debris = Debris("debris");
  const MujocoModel alone(ets7), with_debris(ets7, {}, {debris});
  MujocoModelData alone_data = alone.MakeData();
  MujocoModelData with_debris_data = with_debris.MakeData();
  std::mt19937 rng(17);
  WorstError worst("free body: robot vdot unchanged and debris vdot vs Euler's equations");
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomQ(with_debris, BaseKind::kFree, 13, rng);
    const Eigen::VectorXd v = Uniform(18, 0.8, rng), u = Uniform(6, 50.0, rng);
    Eigen::VectorXd vdot(18), vdot_alone(12);
    with_debris.CalcAcceleration(with_debris_data, q, v, u, vdot);
    alone.CalcAcceleration(alone_data, q.head<13>(), v.head<12>(), u, vdot_alone);
    EXPECT_LT(worst(RelativeError(vdot.head<12>(), vdot_alone)), 1e-14) << "trial " << trial;

    // Torque-free: the centre of mass does not accelerate, I_W wdot + w x I_W w = 0, and the
    // origin (r from it to the centre of mass) accelerates by -wdot x r - w x (w x r).
    const Eigen::Matrix3d R = QuaternionFromWxyz(q.segment<4>(13)).toRotationMatrix();
    const Eigen::Vector3d w = v.segment<3>(12), r = R * debris.mass_properties.center_of_mass;
    const Eigen::Matrix3d I_W = R * debris.mass_properties.inertia * R.transpose();
    const Eigen::Vector3d wdot = -I_W.ldlt().solve(w.cross(I_W * w));
    Vector6d expected;
    expected << wdot, -wdot.cross(r) - w.cross(w.cross(r));
    EXPECT_LT(worst(RelativeError(vdot.tail<6>(), expected)), 1e-12) << "trial " << trial;
  }
  // At rest it stays at rest.
  Eigen::VectorXd vdot(18);
  const Eigen::VectorXd q = RandomQ(with_debris, BaseKind::kFree, 13, rng);
  with_debris.CalcAcceleration(with_debris_data, q, Eigen::VectorXd::Zero(18),
                               Eigen::VectorXd::Zero(6), vdot);
  EXPECT_EQ(vdot.tail<6>(), Vector6d::Zero());
}

// ---------------------------------------------------------------- (e) every shipped robot

TEST(MujocoModel, EveryShippedRobotLoadsWithASymmetricPositiveDefiniteMassMatrix) {
  int robots = 0;
  std::mt19937 rng(19);
  for (const auto& entry : std::filesystem::directory_iterator(RobotPath(""))) {
    if (entry.path().extension() != ".urdf") continue;
    ++robots;
    UrdfOptions options;  // the UR5's file has three leaves: its flange is the tool
    if (entry.path().filename() == "ur5.urdf") options.end_effector = "tool0";
    const RobotModel robot = LoadUrdfFile(entry.path().string(), options);
    const MujocoModel model(robot);
    MujocoModelData model_data = model.MakeData();
    const std::string name = entry.path().filename().string();
    ASSERT_EQ(model.num_q(), robot.num_q()) << name;
    ASSERT_EQ(model.num_v(), robot.num_v()) << name;
    ASSERT_EQ(model.num_joints(), robot.num_joints()) << name;
    Eigen::MatrixXd M(model.num_v(), model.num_v());
    for (int trial = 0; trial < 5; ++trial) {
      model.CalcMassMatrix(model_data, RandomQ(model, robot.base_kind(), robot.num_q(), rng), M);
      EXPECT_EQ(M, M.transpose()) << name;
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success) << name;
    }
  }
  EXPECT_GE(robots, 3);
}

// ---------------------------------------------------------------- errors and allocation

TEST(MujocoModel, MujocosRejectionIsReportedWithItsMessage) {
  const RobotModel paper = LoadUrdfFile(RobotPath("paper.urdf"));
  try {
    const MujocoModel model(paper, {Payload::PointMass("link1", "tool", 1.0)});
    MujocoModelData model_data = model.MakeData();
    FAIL() << "a payload named as a body was accepted";
  } catch (const RobotModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("MuJoCo rejected the MJCF written for the robot: "));
    EXPECT_THAT(e.what(), HasSubstr("repeated name in body array"));
    EXPECT_THAT(e.what(), HasSubstr("Object name = link1"));
  }
  Payload feather = Payload::PointMass("feather", "tool", 1e-20, 1e-20);
  try {
    const MujocoModel model(paper, {}, {feather});
    MujocoModelData model_data = model.MakeData();
    FAIL() << "a free body lighter than mjMINVAL was accepted";
  } catch (const RobotModelError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("mass and inertia of moving bodies must be larger than mjMINVAL"));
  }
}

TEST(MujocoModel, BadArgumentsAreNamed) {
  const MujocoModel model(LoadUrdfFile(RobotPath("ets7.urdf")));
  MujocoModelData model_data = model.MakeData();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(13), v = Eigen::VectorXd::Zero(12), vdot(12);
  EXPECT_THROW(
      {
        try {
          model.CalcAcceleration(model_data, q, v, Eigen::VectorXd::Zero(6), vdot);
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("MujocoModel::CalcAcceleration: q's quaternion at q[0] "
                                          "must be non-zero, got (0, 0, 0, 0)"));
          throw;
        }
      },
      std::invalid_argument);
  q[0] = 1.0;
  EXPECT_THROW(model.CalcAcceleration(model_data, q, v, Eigen::VectorXd::Zero(5), vdot),
               std::invalid_argument);
  EXPECT_THROW(model.CalcBias(model_data, q.head(12), v, vdot), std::invalid_argument);
  EXPECT_THROW(model.CalcBodyPose(model_data, q, "nothing"), std::invalid_argument);
}

TEST(MujocoModel, QueriesDoNotAllocate) {
  const MujocoModel model(LoadUrdfFile(RobotPath("ets7.urdf")), {HeldBox()}, {Debris("debris")});
  MujocoModelData model_data = model.MakeData();
  std::mt19937 rng(23);
  const Eigen::VectorXd q = RandomQ(model, BaseKind::kFree, 13, rng);
  const Eigen::VectorXd v = Uniform(18, 0.5, rng), u = Uniform(6, 10.0, rng);
  Eigen::VectorXd vdot(18), c(18), q_next(20);
  Eigen::MatrixXd M(18, 18);
  const long before = testing::allocation_count();
  model.CalcAcceleration(model_data, q, v, u, vdot);
  model.CalcMassMatrix(model_data, q, M);
  model.CalcBias(model_data, q, v, c);
  const double energy = model.CalcKineticEnergy(model_data, q, v);
  const Vector6d h = model.CalcMomentum(model_data, q, v);
  const Eigen::Isometry3d X = model.CalcBodyPose(model_data, q, "box");
  model.IntegrateQ(model_data, q, v, 0.01, q_next);
  EXPECT_EQ(testing::allocation_count() - before, 0);
  EXPECT_TRUE(vdot.allFinite() && M.allFinite() && c.allFinite() && std::isfinite(energy) &&
              h.allFinite() && X.matrix().allFinite() && q_next.allFinite());
}

}  // namespace
}  // namespace iac

namespace iac {
namespace {

/// Every shipped robot, with and without a held payload: the independent engine's
/// generalized accelerations equal Simbody's (the plant's) at random states and torques.
struct ShippedCase {
  std::string file;
  bool with_payload;
};
void PrintTo(const ShippedCase& c, std::ostream* os) {
  *os << c.file << (c.with_payload ? " + payload" : "");
}
class MujocoVsSimbodyPlant : public ::testing::TestWithParam<ShippedCase> {};

TEST_P(MujocoVsSimbodyPlant, AccelerationsAgreeForEveryShippedRobot) {
  RobotSetup setup{
      LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/" + GetParam().file), {}, {}};
  if (GetParam().with_payload) {
    Payload box = HeldBox();
    if (setup.robot.base_kind() == BaseKind::kPlanar) {  // stays in the plane
      box.pose = Eigen::Isometry3d::Identity();
      box.pose.translation() = Eigen::Vector3d(0.1, -0.05, 0.0);
      box.mass_properties.center_of_mass.z() = 0.0;
      box.mass_properties.inertia = Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal();
    }
    setup.payloads.push_back(box);
  }
  const MujocoModel mujoco(setup.robot, setup.payloads);
  MujocoModelData mujoco_data = mujoco.MakeData();
  const SimbodyPlant plant("plant", setup);
  auto context = plant.CreateDefaultContext();
  WorstError worst("mujoco vs simbody, " + GetParam().file);
  std::mt19937 rng(41);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomQ(mujoco, setup.robot.base_kind(), setup.robot.num_q(), rng);
    const Eigen::VectorXd v = Uniform(mujoco.num_v(), 1.0, rng);
    const Eigen::VectorXd u = Uniform(mujoco.num_joints(), 20.0, rng);
    context->mutable_continuous_state(plant) = plant.MakeContinuousState(q, v);
    context->FixInput(plant.input("u"), u);
    Eigen::VectorXd simbody(mujoco.num_v());
    simbody << context->Eval(plant.output("xdd_s")), context->Eval(plant.output("qdd_m"));
    Eigen::VectorXd vdot(mujoco.num_v());
    mujoco.CalcAcceleration(mujoco_data, q, v, u, vdot);
    EXPECT_LT(worst(RelativeError(vdot, simbody)), 1e-8) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, MujocoVsSimbodyPlant,
    ::testing::Values(ShippedCase{"paper.urdf", false}, ShippedCase{"paper.urdf", true},
                      ShippedCase{"planar3.urdf", false}, ShippedCase{"planar3.urdf", true},
                      ShippedCase{"ets7.urdf", false}, ShippedCase{"ets7.urdf", true}));

TEST(MujocoModel, TwoThreadsQueryOneModelWithTwoDataObjectsAtOnce) {
  const MujocoModel model(LoadUrdfFile(RobotPath("ets7.urdf")), {HeldBox()}, {Debris("debris")});
  std::mt19937 rng(13);
  const int nv = model.num_v();
  std::vector<Eigen::VectorXd> qs(200), vs(200), expected(200);
  // M, c and the momentum at a state, in one vector.
  const auto queries = [&](MujocoModelData& data, int i) {
    Eigen::VectorXd all(nv * nv + nv + 6);
    Eigen::MatrixXd M(nv, nv);
    model.CalcMassMatrix(data, qs[i], M);
    all.head(nv * nv) = M.reshaped();
    model.CalcBias(data, qs[i], vs[i], all.segment(nv * nv, nv));
    all.tail(6) = model.CalcMomentum(data, qs[i], vs[i]);
    return all;
  };
  MujocoModelData reference = model.MakeData();
  for (int i = 0; i < 200; ++i) {
    qs[i] = RandomQ(model, BaseKind::kFree, model.num_q() - 7, rng);
    vs[i] = Uniform(nv, 1.0, rng);
    expected[i] = queries(reference, i);
  }
  std::vector<Eigen::VectorXd> forward(200), backward(200);
  std::thread one([&] {
    MujocoModelData data = model.MakeData();
    for (int i = 0; i < 200; ++i) forward[i] = queries(data, i);
  });
  std::thread two([&] {
    MujocoModelData data = model.MakeData();
    for (int i = 199; i >= 0; --i) backward[i] = queries(data, i);
  });
  one.join();
  two.join();
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(forward[i], expected[i]) << i;
    EXPECT_EQ(backward[i], expected[i]) << i;
  }
  const MujocoModel other(LoadUrdfFile(RobotPath("ets7.urdf")));
  MujocoModelData foreign = other.MakeData();
  Eigen::MatrixXd M(nv, nv);
  EXPECT_THAT([&] { model.CalcMassMatrix(foreign, qs[0], M); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "MujocoModel::CalcMassMatrix: the data was made by another model")));
}

}  // namespace
}  // namespace iac
