#include "plant/mujoco/mujoco_dynamics_model.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant/model/planar_setup.h"
#include "plant/model/robot_model_error.h"
#include "plant/simbody/simbody_model.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/allocation_count.h"
#include "tests/plant/all_model_queries.h"
#include "tests/plant/worst_errors.h"

// A named namespace: this file shares a unity batch with the other tests of the folder.
namespace iac::mujoco_dynamics_model_test {

/// |a - b| / max(|b|, 1) in the Frobenius norm: relative where the numbers are large,
/// absolute where they are small (a V near zero at a slow state).
double Mismatch(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1.0);
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& axis_angle, const Eigen::Vector3d& position) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).toRotationMatrix();
  X.translation() = position;
  return X;
}

/// A 40 kg box off its frame's origin, turned, with an offset centre of mass and a full
/// inertia.
Payload HeldBox(const std::string& frame) {
  Payload box;
  box.name = "box";
  box.frame = frame;
  box.pose = Pose(Eigen::Vector3d(0.2, -0.4, 0.3), Eigen::Vector3d(0.05, 0.1, -0.2));
  box.mass_properties.mass = 40.0;
  box.mass_properties.center_of_mass = Eigen::Vector3d(0.05, -0.02, 0.01);
  const Eigen::Matrix3d R = Pose(Eigen::Vector3d(0.3, -0.7, 1.1), Eigen::Vector3d::Zero()).linear();
  const Eigen::Matrix3d inertia = R * Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal() * R.transpose();
  box.mass_properties.inertia = 0.5 * (inertia + inertia.transpose());
  box.grasp_time = 3.0;  // a schedule: the models hold it all the same
  return box;
}

/// What the robot carries: nothing, the box, or the paper's 200 kg point mass at the tool.
enum class Load { kNone, kBox, kPointMass };

struct Case {
  /// A shipped robot (plant/urdf/shipped_robots.h) as its file has it, or "ets7-planar",
  /// "ets7-fixed": ETS-VII's arm on a planar or a welded base at a turned pose;
  /// "ur5-servicer": the UR5 mounted on a 500 kg servicer as its scenarios fly it.
  std::string robot;
  TaskKind task;
  Load load;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.robot << " " << TaskKindName(c.task)
      << (c.load == Load::kBox         ? " box"
          : c.load == Load::kPointMass ? " 200 kg"
                                       : "");
}

std::string RobotPath(const std::string& name) {
  return std::string(IAC_SOURCE_DIR) + "/robots/" + name + ".urdf";
}

RobotModel LoadCaseRobot(const std::string& name) {
  UrdfOptions options;
  if (name.rfind("ur5", 0) == 0) options.end_effector = "tool0";  // as its scenarios
  if (name == "ur5-servicer") {
    options.mount.emplace();
    options.mount->pose.translation() = Eigen::Vector3d(0, 0, 0.5);
    return LoadUrdfFile(RobotPath("ur5"), options);
  }
  const std::size_t dash = name.find('-');
  const RobotModel shipped = LoadUrdfFile(RobotPath(name.substr(0, dash)), options);
  if (dash == std::string::npos) return shipped;
  const BaseKind kind = name.substr(dash + 1) == "fixed" ? BaseKind::kFixed : BaseKind::kPlanar;
  return RobotModel(kind, Pose(Eigen::Vector3d(0.4, -0.3, 1.2), Eigen::Vector3d(1, 2, 3)),
                    shipped.bodies(), shipped.joints(), shipped.frames(),
                    shipped.end_effector_frame().name);
}

RobotSetup MakeCaseSetup(const Case& c) {
  RobotSetup setup{LoadCaseRobot(c.robot), {}, {}};
  setup.task.kind = c.task;
  setup.task.offset = Pose(Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d(0.05, -0.1, 0.0));
  const std::string& tool = setup.robot.end_effector_frame().name;
  if (c.load == Load::kBox) setup.payloads.push_back(HeldBox(tool));
  if (c.load == Load::kPointMass)
    setup.payloads.push_back(Payload::PointMass("payload", tool, 200));
  return setup;
}

/// A random state: angles and positions in [-2, 2], rates in [-1, 1]; a free base's
/// quaternion of length 0.7 to 1.3 (both engines normalize it).
void RandomState(const RobotModel& robot, std::mt19937& rng, Eigen::VectorXd* q,
                 Eigen::VectorXd* v) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  *q = Eigen::VectorXd::NullaryExpr(robot.num_q(), [&] { return 2.0 * uniform(rng); });
  *v = Eigen::VectorXd::NullaryExpr(robot.num_v(), [&] { return uniform(rng); });
  if (robot.base_kind() == BaseKind::kFree) {
    q->head<4>() = (1.0 + 0.3 * uniform(rng)) * q->head<4>().normalized();
  }
}

/// Every query of both models at (q, v), compared query by query.
void CompareAt(const SimbodyModel& simbody, DynamicsModelData& simbody_data,
               const MujocoDynamicsModel& mujoco, DynamicsModelData& mujoco_data,
               const Eigen::VectorXd& q, const Eigen::VectorXd& v, testing::WorstErrors& worst) {
  constexpr double kTolerance = 1e-9;
  const int nb = simbody.num_base_v(), n = simbody.num_joints();
  ReducedDynamics ds = ReducedDynamics::Sized(nb, n), dm = ds;
  simbody.CalcReducedDynamics(simbody_data, q, v, &ds);
  mujoco.CalcReducedDynamics(mujoco_data, q, v, &dm);
  const std::vector<std::pair<const char*, std::pair<Eigen::MatrixXd, Eigen::MatrixXd>>> pairs = {
      {"H_ss", {dm.H_ss, ds.H_ss}}, {"H_sm", {dm.H_sm, ds.H_sm}}, {"H_mm", {dm.H_mm, ds.H_mm}},
      {"V_s", {dm.V_s, ds.V_s}},    {"V_mq", {dm.V_mq, ds.V_mq}}, {"H_m", {dm.H_m, ds.H_m}},
      {"V_m", {dm.V_m, ds.V_m}}};
  for (const auto& [name, values] : pairs) {
    EXPECT_LT(worst(name, Mismatch(values.first, values.second)), kTolerance) << name;
  }
  TaskKinematics ks = TaskKinematics::Sized(simbody.task_kind(), nb, n), km = ks;
  simbody.CalcTaskKinematics(simbody_data, q, v, &ks);
  mujoco.CalcTaskKinematics(mujoco_data, q, v, &km);
  Eigen::MatrixXd Js_star, Jm_star;
  simbody.CalcGeneralizedJacobian(simbody_data, q, v, &Js_star);
  mujoco.CalcGeneralizedJacobian(mujoco_data, q, v, &Jm_star);
  const std::vector<std::pair<const char*, std::pair<Eigen::MatrixXd, Eigen::MatrixXd>>> task = {
      {"pose", {km.pose, ks.pose}}, {"velocity", {km.velocity, ks.velocity}},
      {"J_s", {km.J_s, ks.J_s}},    {"J_m", {km.J_m, ks.J_m}},
      {"bias", {km.bias, ks.bias}}, {"J_star", {Jm_star, Js_star}}};
  for (const auto& [name, values] : task) {
    EXPECT_LT(worst(name, Mismatch(values.first, values.second)), kTolerance) << name;
  }
  Eigen::VectorXd xs, xm;
  simbody.CalcGeneralizedParameters(simbody_data, q, v, &xs);
  mujoco.CalcGeneralizedParameters(mujoco_data, q, v, &xm);
  EXPECT_LT(worst("x", Mismatch(xm, xs)), kTolerance);
  const SystemMomentum hs = simbody.CalcMomentum(simbody_data, q, v);
  const SystemMomentum hm = mujoco.CalcMomentum(mujoco_data, q, v);
  EXPECT_LT(worst("L", Mismatch(hm.angular, hs.angular)), kTolerance);
  EXPECT_LT(worst("p", Mismatch(hm.linear, hs.linear)), kTolerance);
  EXPECT_LT(worst("c", Mismatch(hm.center_of_mass, hs.center_of_mass)), kTolerance);
  const double es = simbody.CalcKineticEnergy(simbody_data, q, v);
  const double em = mujoco.CalcKineticEnergy(mujoco_data, q, v);
  EXPECT_LT(worst("T", std::abs(em - es) / std::max(std::abs(es), 1.0)), kTolerance);
}

class MujocoDynamicsModelCases : public ::testing::TestWithParam<Case> {};

TEST_P(MujocoDynamicsModelCases, EveryQueryEqualsTheSimbodyModelsAtRandomStates) {
  const RobotSetup setup = MakeCaseSetup(GetParam());
  const SimbodyModel simbody(setup);
  const MujocoDynamicsModel mujoco(setup);
  ASSERT_EQ(mujoco.num_q(), simbody.num_q());
  ASSERT_EQ(mujoco.num_v(), simbody.num_v());
  ASSERT_EQ(mujoco.num_base_v(), simbody.num_base_v());
  EXPECT_EQ(mujoco.engine(), PlantEngine::kMujoco);
  DynamicsModelData simbody_data = simbody.MakeData(), mujoco_data = mujoco.MakeData();
  std::ostringstream name;
  PrintTo(GetParam(), &name);
  testing::WorstErrors worst("MujocoDynamicsModel vs SimbodyModel, " + name.str());
  std::mt19937 rng(41);
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::VectorXd q, v;
    RandomState(setup.robot, rng, &q, &v);
    SCOPED_TRACE("trial " + std::to_string(trial));
    CompareAt(simbody, simbody_data, mujoco, mujoco_data, q, v, worst);
  }
}

INSTANTIATE_TEST_SUITE_P(
    ShippedRobots, MujocoDynamicsModelCases,
    ::testing::Values(Case{"paper", TaskKind::kPlanarPosition, Load::kNone},
                      Case{"paper", TaskKind::kPlanarPosition, Load::kPointMass},
                      Case{"paper", TaskKind::kPose, Load::kBox},
                      Case{"planar3", TaskKind::kPlanarPosition, Load::kNone},
                      Case{"planar3", TaskKind::kPosition, Load::kBox},
                      Case{"ets7", TaskKind::kPose, Load::kNone},
                      Case{"ets7", TaskKind::kPose, Load::kBox},
                      Case{"ets7", TaskKind::kPosition, Load::kPointMass},
                      Case{"ets7", TaskKind::kPlanarPosition, Load::kBox},
                      Case{"ets7-planar", TaskKind::kPlanarPosition, Load::kBox},
                      Case{"ets7-fixed", TaskKind::kPose, Load::kBox},
                      Case{"ur5", TaskKind::kPose, Load::kNone},
                      Case{"ur5-servicer", TaskKind::kPose, Load::kBox}));

// The queries interleaved at different states, and repeated at one, give what a fresh data
// gives (the stages realized per (q, v) are never stale).
TEST(MujocoDynamicsModel, InterleavedQueriesAreNotStale) {
  const RobotSetup setup = MakeCaseSetup(Case{"ets7", TaskKind::kPose, Load::kBox});
  const MujocoDynamicsModel model(setup);
  DynamicsModelData data = model.MakeData();
  std::mt19937 rng(3);
  Eigen::VectorXd q1, v1, q2, v2;
  RandomState(setup.robot, rng, &q1, &v1);
  RandomState(setup.robot, rng, &q2, &v2);
  TaskKinematics k1 = TaskKinematics::Sized(TaskKind::kPose, 6, 6), k2 = k1, fresh = k1;
  model.CalcTaskKinematics(data, q1, v1, &k1);
  model.CalcKineticEnergy(data, q2, v2);
  model.CalcTaskKinematics(data, q2, v1, &k2);  // only q changes
  DynamicsModelData other = model.MakeData();
  model.CalcTaskKinematics(other, q2, v1, &fresh);
  Eigen::MatrixXd J2, J_fresh;
  model.CalcGeneralizedJacobian(data, q2, v1, &J2);
  model.CalcGeneralizedJacobian(other, q2, v1, &J_fresh);
  EXPECT_EQ(J2, J_fresh);
  EXPECT_EQ(k2.J_m, fresh.J_m);
  EXPECT_EQ(k2.bias, fresh.bias);
  model.CalcTaskKinematics(data, q2, v2, &k2);  // only v changes
  model.CalcTaskKinematics(other, q2, v2, &fresh);
  EXPECT_EQ(k2.bias, fresh.bias);
  EXPECT_EQ(k2.velocity, fresh.velocity);
  EXPECT_NE(k1.pose, k2.pose);
}

// After MakeData and one query to size the outputs, no query allocates, at a new state or
// at the same one (MuJoCo works in its mjData's arena).
TEST(MujocoDynamicsModel, QueriesDoNotAllocate) {
  const RobotSetup setup = MakeCaseSetup(Case{"ets7", TaskKind::kPose, Load::kBox});
  const MujocoDynamicsModel model(setup);
  DynamicsModelData data = model.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(6, 6);
  TaskKinematics k = TaskKinematics::Sized(TaskKind::kPose, 6, 6);
  Eigen::VectorXd x(42), q, v;
  std::mt19937 rng(7);
  RandomState(setup.robot, rng, &q, &v);
  const long before = testing::allocation_count().load();
  for (int i = 0; i < 5; ++i) {
    q[8] += 0.01;
    v[7] -= 0.02;
    model.CalcReducedDynamics(data, q, v, &d);
    model.CalcTaskKinematics(data, q, v, &k);
    model.CalcGeneralizedParameters(data, q, v, &x);
    model.CalcMomentum(data, q, v);
    model.CalcKineticEnergy(data, q, v);
    q[9] += 0.01;  // a new state for each query kind first
    model.CalcKineticEnergy(data, q, v);
    model.CalcTaskKinematics(data, q, v, &k);
  }
  EXPECT_EQ(testing::allocation_count().load() - before, 0);
}

TEST(MujocoDynamicsModel, TwoThreadsQueryOneModelWithTwoDataObjectsAtOnce) {
  const RobotSetup setup = MakeCaseSetup(Case{"ets7", TaskKind::kPose, Load::kBox});
  const MujocoDynamicsModel model(setup);
  std::mt19937 rng(11);
  std::vector<Eigen::VectorXd> qs(100), vs(100), expected(100), forward(100), backward(100);
  DynamicsModelData reference = model.MakeData();
  for (int i = 0; i < 100; ++i) {
    RandomState(setup.robot, rng, &qs[i], &vs[i]);
    expected[i] = testing::AllModelQueries(model, reference, qs[i], vs[i]);
  }
  std::thread one([&] {
    DynamicsModelData data = model.MakeData();
    for (int i = 0; i < 100; ++i) forward[i] = testing::AllModelQueries(model, data, qs[i], vs[i]);
  });
  std::thread two([&] {
    DynamicsModelData data = model.MakeData();
    for (int i = 99; i >= 0; --i) backward[i] = testing::AllModelQueries(model, data, qs[i], vs[i]);
  });
  one.join();
  two.join();
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(forward[i], expected[i]) << i;
    EXPECT_EQ(backward[i], expected[i]) << i;
  }
}

TEST(MujocoDynamicsModel, AnInvalidSetupIsNamed) {
  RobotSetup setup = MakeCaseSetup(Case{"ets7", TaskKind::kPose, Load::kBox});
  setup.payloads[0].frame = "nose";
  EXPECT_THAT([&] { MujocoDynamicsModel model(setup); },
              ::testing::ThrowsMessage<RobotModelError>(::testing::HasSubstr("nose")));
}

}  // namespace iac::mujoco_dynamics_model_test
