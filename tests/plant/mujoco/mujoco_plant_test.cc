#include "plant/mujoco/mujoco_plant.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/event.h"
#include "framework/primitives/time_function_source.h"
#include "framework/simulation_failure.h"
#include "framework/simulator.h"
#include "framework/state_update.h"
#include "plant/make_plant.h"
#include "plant/model/planar_setup.h"
#include "plant/simbody/simbody_plant.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/allocation_count.h"
#include "tests/plant/arbitrary_torques.h"
#include "tests/plant/worst_errors.h"
#include "tests/relative_error.h"

namespace iac {
namespace {

using ::testing::HasSubstr;
using Vector7d = Eigen::Matrix<double, 7, 1>;

std::string ShippedRobotPath(const std::string& name) {
  return std::string(IAC_SOURCE_DIR) + "/robots/" + name + ".urdf";
}

using testing::RelativeError;

Eigen::VectorXd UniformVector(int size, double bound, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-bound, bound);
  Eigen::VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = uniform(rng);
  return x;
}

Eigen::Vector4d UnitQuaternion(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Vector4d(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
}

Eigen::Isometry3d AxisAnglePose(const Eigen::Vector3d& axis_angle,
                                const Eigen::Vector3d& position) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (axis_angle.norm() > 0.0) {
    X.linear() = Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).toRotationMatrix();
  }
  X.translation() = position;
  return X;
}

Vector7d PoseVector(const Eigen::Isometry3d& X) {
  Vector7d pose;
  pose << WxyzFromQuaternion(CanonicalQuaternion(Eigen::Quaterniond(X.linear()))), X.translation();
  return pose;
}

Eigen::Isometry3d PoseFromVector(const Eigen::Ref<const Eigen::VectorXd>& pose) {
  return AxisAnglePose(Eigen::Vector3d::Zero(), pose.tail<3>()) *
         Eigen::Isometry3d(QuaternionFromWxyz(pose.head<4>()).normalized());
}

// ---------------------------------------------------------------- the setups

/// What the robot carries: nothing, a payload held at a general pose, or one flying free
/// (scheduled for a grasp at 100 s).
enum class Load { kNone, kHeld, kFree };

struct Case {
  std::string robot;
  TaskKind task;
  Load load;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.robot << " " << TaskKindName(c.task)
      << (c.load == Load::kNone   ? ""
          : c.load == Load::kHeld ? " held"
                                  : " free");
}

/// A 40 kg box off its frame's origin, turned, with an offset centre of mass and a full
/// inertia; on a planar base turned only about the plane normal (z).
Payload Box(bool planar) {
  Payload box;
  box.name = "box";
  box.frame = "tool";
  box.pose = planar
                 ? AxisAnglePose(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0.1, -0.05, 0.02))
                 : AxisAnglePose(Eigen::Vector3d(0.2, -0.4, 0.3), Eigen::Vector3d(0.05, 0.1, -0.2));
  box.mass_properties.mass = 40.0;
  box.mass_properties.center_of_mass = Eigen::Vector3d(0.05, -0.02, 0.01);
  const Eigen::Matrix3d R =
      AxisAnglePose(Eigen::Vector3d(0.3, -0.7, 1.1), Eigen::Vector3d::Zero()).linear();
  const Eigen::Matrix3d inertia = R * Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal() * R.transpose();
  box.mass_properties.inertia = 0.5 * (inertia + inertia.transpose());
  return box;
}

/// The arms of other people's URDF files (tests/data/robots/) and the test arm fixed to
/// world, by name: the file below tests/data/ and the end effector.
const std::map<std::string, std::pair<std::string, std::string>>& MountedArms() {
  static const std::map<std::string, std::pair<std::string, std::string>> arms = {
      {"mounted", {"world_fixed_arm.urdf", "tool"}},
      {"ur5", {"robots/ur5_robot.urdf", "tool0"}},
      {"panda", {"robots/panda.urdf", "panda_hand_tcp"}},
      {"kinova", {"robots/kinova.urdf", "j2s6s200_end_effector"}},
  };
  return arms;
}

/// A shipped robot by name; "ets7-fixed", "ets7-planar": ETS-VII's arm on a welded or a
/// planar base at a turned pose instead; a mounted arm of MountedArms().
RobotModel LoadRobot(const std::string& name) {
  if (const auto arm = MountedArms().find(name); arm != MountedArms().end()) {
    UrdfOptions options;  // on a 500 kg spacecraft, the root 0.5 m off its centre, turned
    options.end_effector = arm->second.second;
    options.mount.emplace();
    options.mount->pose = AxisAnglePose(Eigen::Vector3d(0.1, 0.2, 0), Eigen::Vector3d(0.2, 0, 0.5));
    return LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/tests/data/" + arm->second.first, options);
  }
  const std::size_t dash = name.find('-');
  const RobotModel shipped = LoadUrdfFile(ShippedRobotPath(name.substr(0, dash)));
  if (dash == std::string::npos) return shipped;
  const BaseKind kind = name.substr(dash + 1) == "fixed" ? BaseKind::kFixed : BaseKind::kPlanar;
  return RobotModel(kind, AxisAnglePose(Eigen::Vector3d(0.4, -0.3, 1.2), Eigen::Vector3d(1, 2, 3)),
                    shipped.bodies(), shipped.joints(), shipped.frames(),
                    shipped.end_effector_frame().name);
}

RobotSetup MakeSetup(const Case& c) {
  RobotSetup setup{LoadRobot(c.robot), {}, {}};
  setup.task.kind = c.task;
  setup.task.offset =
      AxisAnglePose(Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d(0.05, -0.1, 0.0));
  if (c.task == TaskKind::kPlanarPosition) setup.task.offset = Eigen::Isometry3d::Identity();
  if (c.load != Load::kNone) {
    Payload box = Box(setup.robot.base_kind() == BaseKind::kPlanar);
    if (c.load == Load::kFree) box.grasp_time = 100.0;
    setup.payloads.push_back(box);
  }
  return setup;
}

/// Both plants of one setup, with a context each.
struct Plants {
  explicit Plants(const RobotSetup& setup)
      : simbody("plant", setup),
        mujoco("plant", setup),
        simbody_context(simbody.CreateDefaultContext()),
        mujoco_context(mujoco.CreateDefaultContext()) {}
  SimbodyPlant simbody;
  MujocoPlant mujoco;
  std::unique_ptr<Context> simbody_context;
  std::unique_ptr<Context> mujoco_context;
};

const DiscreteValue<bool>& HeldFlag(const LeafBlock& plant, const std::string& payload) {
  return static_cast<const DiscreteValue<bool>&>(plant.state_group("held_" + payload));
}

/// A random state of the Simbody plant (robot and each payload's relative coordinates, held
/// or free as `load` says) and torques, copied into the MuJoCo plant: the robot's q and v,
/// each payload's flag, pose and twist in W, and a held payload's hold pose X_FP.
void SetRandomState(Plants& p, Load load, std::mt19937& rng) {
  const RobotModel& robot = p.simbody.setup().robot;
  Eigen::VectorXd q = UniformVector(robot.num_q(), 2.0, rng),
                  v = UniformVector(robot.num_v(), 1.0, rng);
  if (robot.base_kind() == BaseKind::kFree) {  // not of unit length: both plants normalize
    q.head<4>() = (1.0 + UniformVector(1, 0.3, rng)[0]) * UnitQuaternion(rng);
  }
  Eigen::VectorXd x = p.simbody.MakeContinuousState(q, v);
  const int nq = robot.num_q(), nq_all = p.simbody.num_state_q(), nv = robot.num_v();
  if (p.simbody.num_payloads() > 0) {  // relative coordinates: a held payload is locked there
    const int payload_q = nq_all - nq, payload_u = p.simbody.num_state_u() - nv;
    x.segment(nq, payload_q) = UniformVector(payload_q, 0.3, rng);
    if (payload_q == 7) x.segment<4>(nq) = UnitQuaternion(rng);
    if (load == Load::kFree) x.segment(nq_all + nv, payload_u) = UniformVector(payload_u, 0.5, rng);
    HeldFlag(p.simbody, "box").Set(*p.simbody_context, load == Load::kHeld);
  }
  p.simbody_context->mutable_continuous_state() = x;
  const Eigen::VectorXd u = UniformVector(robot.num_joints(), 20.0, rng);
  p.simbody_context->FixInput(0, u);
  p.mujoco_context->FixInput(0, u);
  p.mujoco_context->mutable_continuous_state() = p.mujoco.MakeContinuousState(q, v);
  if (p.mujoco.num_payloads() == 0) return;
  const Eigen::VectorXd pose = p.simbody_context->Eval(p.simbody.output("payload_poses"));
  const Eigen::VectorXd twist = p.simbody_context->Eval(p.simbody.output("payload_velocities"));
  HeldFlag(p.mujoco, "box").Set(*p.mujoco_context, load == Load::kHeld);
  p.mujoco.state_group("pose_box").Mutable(*p.mujoco_context) = pose;
  p.mujoco.state_group("twist_box").Mutable(*p.mujoco_context) = twist;
  const Eigen::Isometry3d X_WF = robot.FramePose("tool", q);
  p.mujoco.state_group("hold_box").Mutable(*p.mujoco_context) =
      PoseVector(X_WF.inverse() * PoseFromVector(pose));
}

bool IsAcceleration(const std::string& output) {
  return output == "qdd_m" || output == "xdd_s" || output == "ee_acceleration";
}

// ---------------------------------------------------------------- the block's interface

class MujocoPlantCases : public ::testing::TestWithParam<Case> {};

TEST_P(MujocoPlantCases, PortsFlagsAndEventsAreTheSimbodyPlants) {
  const Plants p(MakeSetup(GetParam()));
  ASSERT_EQ(p.mujoco.num_inputs(), 1);
  EXPECT_EQ(p.mujoco.input(0).name(), "u");
  EXPECT_EQ(p.mujoco.input(0).size(), p.simbody.input(0).size());
  ASSERT_EQ(p.mujoco.num_outputs(), p.simbody.num_outputs());
  for (int i = 0; i < p.simbody.num_outputs(); ++i) {
    const OutputPort& expected = p.simbody.output(i);
    const OutputPort& actual = p.mujoco.output(i);
    EXPECT_EQ(actual.name(), expected.name());
    EXPECT_EQ(actual.rows(), expected.rows()) << expected.name();
    EXPECT_EQ(actual.cols(), expected.cols()) << expected.name();
    EXPECT_EQ(p.mujoco.HasDirectFeedthrough(0, i), p.simbody.HasDirectFeedthrough(0, i))
        << expected.name();
  }
  std::set<std::string> simbody_events, mujoco_events;
  for (const Event& e : p.simbody.events()) simbody_events.insert(e.name);
  for (const Event& e : p.mujoco.events()) mujoco_events.insert(e.name);
  EXPECT_EQ(mujoco_events, simbody_events);
  for (const Payload& payload : p.simbody.setup().payloads) {
    const BlockContext& c = p.mujoco_context->block_context(p.mujoco);
    EXPECT_EQ(HeldFlag(p.mujoco, payload.name).Get(c),
              HeldFlag(p.simbody, payload.name).Get(p.simbody_context->block_context(p.simbody)));
  }
  EXPECT_EQ(p.mujoco.num_q(), p.simbody.num_q());
  EXPECT_EQ(p.mujoco.num_v(), p.simbody.num_v());
}

TEST_P(MujocoPlantCases, EveryOutputEqualsTheSimbodyPlantsAtRandomStates) {
  Plants p(MakeSetup(GetParam()));
  std::ostringstream name;
  PrintTo(GetParam(), &name);
  testing::WorstErrors worst("MujocoPlant vs SimbodyPlant, " + name.str() + ", relative");
  std::mt19937 rng(31);
  for (int trial = 0; trial < 8; ++trial) {
    SetRandomState(p, GetParam().load, rng);
    for (int i = 0; i < p.simbody.num_outputs(); ++i) {
      const std::string& output = p.simbody.output(i).name();
      // x_true holds H_m^-1 (ETS-VII's is ill-conditioned); the rest is kinematics, M or c.
      const double tolerance = IsAcceleration(output) ? 1e-8 : output == "x_true" ? 1e-10 : 1e-12;
      const Eigen::VectorXd expected = p.simbody_context->Eval(p.simbody.output(i));
      const Eigen::VectorXd actual = p.mujoco_context->Eval(p.mujoco.output(i));
      ASSERT_EQ(actual.size(), expected.size()) << output;
      if (expected.size() == 0) continue;
      EXPECT_LT(worst(output, RelativeError(actual, expected)), tolerance)
          << output << " trial " << trial << "\n  mujoco  " << actual.transpose() << "\n  simbody "
          << expected.transpose();
    }
    // The robot's part of the derivative: [qdot; vdot].
    Eigen::VectorXd simbody_xdot(p.simbody_context->continuous_state().size());
    Eigen::VectorXd mujoco_xdot(p.mujoco_context->continuous_state().size());
    p.simbody_context->CalcTimeDerivatives(simbody_xdot);
    p.mujoco_context->CalcTimeDerivatives(mujoco_xdot);
    const int nq = p.mujoco.num_q(), nv = p.mujoco.num_v();
    EXPECT_LT(worst("qdot", RelativeError(mujoco_xdot.head(nq), simbody_xdot.head(nq))), 1e-14);
    EXPECT_LT(worst("vdot", RelativeError(mujoco_xdot.segment(nq, nv),
                                          simbody_xdot.segment(p.simbody.num_state_q(), nv))),
              1e-8);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, MujocoPlantCases,
                         ::testing::Values(Case{"paper", TaskKind::kPlanarPosition, Load::kNone},
                                           Case{"paper", TaskKind::kPlanarPosition, Load::kHeld},
                                           Case{"paper", TaskKind::kPlanarPosition, Load::kFree},
                                           Case{"planar3", TaskKind::kPlanarPosition, Load::kNone},
                                           Case{"planar3", TaskKind::kPosition, Load::kHeld},
                                           Case{"planar3", TaskKind::kPose, Load::kFree},
                                           Case{"ets7", TaskKind::kPose, Load::kNone},
                                           Case{"ets7", TaskKind::kPose, Load::kHeld},
                                           Case{"ets7", TaskKind::kPosition, Load::kFree},
                                           Case{"ets7", TaskKind::kPlanarPosition, Load::kHeld},
                                           Case{"ets7-fixed", TaskKind::kPose, Load::kHeld},
                                           Case{"ets7-fixed", TaskKind::kPosition, Load::kFree},
                                           Case{"ets7-planar", TaskKind::kPlanarPosition,
                                                Load::kHeld},
                                           Case{"mounted", TaskKind::kPosition, Load::kHeld},
                                           Case{"mounted", TaskKind::kPose, Load::kFree},
                                           Case{"ur5", TaskKind::kPose, Load::kNone},
                                           Case{"panda", TaskKind::kPose, Load::kNone},
                                           Case{"kinova", TaskKind::kPosition, Load::kNone}));

// ---------------------------------------------------------------- simulated with both engines

using testing::ArbitraryTorques;

/// What the monitor saw after every step.
struct Trajectory {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, payload_poses, momentum;
};

/// ArbitraryTorques() * `torque_scale` -> the plant of `engine`, RK4 at 1 ms from (q0, v0) to
/// t_end.
Trajectory Simulate(PlantEngine engine, const RobotSetup& setup, const Eigen::VectorXd& q0,
                    const Eigen::VectorXd& v0, double torque_scale, double t_end) {
  DiagramBuilder builder("rig");
  auto& torque = builder.Add<TimeFunctionSource>(
      "torque", setup.robot.num_joints(), [torque_scale](double t, Eigen::Ref<Eigen::VectorXd> u) {
        ArbitraryTorques(t, u);
        u *= torque_scale;
      });
  LeafBlock& plant = builder.AddBlock(MakePlant(engine, "plant", setup, q0, v0));
  builder.Connect(torque.output("y"), plant.input("u"));
  const std::unique_ptr<Diagram> diagram = builder.Build();
  Simulator simulator(*diagram);
  Trajectory run;
  simulator.set_monitor([&](const Context& c) {
    run.t.push_back(c.time());
    run.q.push_back(c.Eval(plant.output("q")));
    run.payload_poses.push_back(c.Eval(plant.output("payload_poses")));
    run.momentum.push_back(c.Eval(plant.output("momentum")));
    return MonitorVerdict{};
  });
  const SimulationResult result = simulator.AdvanceTo(t_end);
  EXPECT_TRUE(result.reached_end()) << PlantEngineName(engine) << ": " << result.message;
  return run;
}

/// The largest differences between two runs over time, and each one's momentum drift.
struct Comparison {
  double q = 0.0;                                  // rad or m, max norm
  double payload_pose = 0.0;                       // max norm of [quaternion; position]
  double simbody_drift = 0.0, mujoco_drift = 0.0;  // max |h - h(0)| / |h(0)|
};

Comparison Compare(const Trajectory& simbody, const Trajectory& mujoco) {
  Comparison c;
  EXPECT_EQ(mujoco.t, simbody.t);
  const std::size_t steps = std::min(mujoco.t.size(), simbody.t.size());
  for (std::size_t i = 0; i < steps; ++i) {
    c.q = std::max(c.q, (mujoco.q[i] - simbody.q[i]).lpNorm<Eigen::Infinity>());
    c.payload_pose =
        std::max(c.payload_pose,
                 (mujoco.payload_poses[i] - simbody.payload_poses[i]).lpNorm<Eigen::Infinity>());
    const auto drift = [i](const Trajectory& run) {
      return (run.momentum[i] - run.momentum[0]).norm() / run.momentum[0].norm();
    };
    c.simbody_drift = std::max(c.simbody_drift, drift(simbody));
    c.mujoco_drift = std::max(c.mujoco_drift, drift(mujoco));
  }
  std::cout << "[ measured ] max |q diff| " << c.q << ", max |payload pose diff| " << c.payload_pose
            << ", momentum drift simbody " << c.simbody_drift << " mujoco " << c.mujoco_drift
            << " over " << steps << " steps\n";
  return c;
}

TEST(MujocoPlant, PaperRobotReleasingItsPayloadFollowsTheSimbodyTrajectory) {
  RobotParameters truth = RobotParameters::Paper();
  truth.payload_mass = 505.0;  // the paper's second experiment, released at 0.5 s
  const RobotSetup setup = PlanarSetup(truth, 0.5);
  Eigen::VectorXd q0(5), v0(5);  // moving, so that the momentum is not zero
  q0 << 0.1, 0.3, -0.2, 0.0, 2 * M_PI / 3;
  v0 << 0.05, 0.02, -0.03, 0.2, -0.3;
  const Trajectory simbody = Simulate(PlantEngine::kSimbody, setup, q0, v0, 1.0, 10.0);
  const Trajectory mujoco = Simulate(PlantEngine::kMujoco, setup, q0, v0, 1.0, 10.0);
  ASSERT_GE(mujoco.t.size(), 10000u);
  const Comparison c = Compare(simbody, mujoco);
  EXPECT_LT(c.q, 1e-9);
  EXPECT_LT(c.payload_pose, 1e-9);  // held, then flying straight
  EXPECT_LT(c.mujoco_drift, 1e-9);
}

RobotSetup Ets7WithPayloads() {
  RobotSetup setup{LoadUrdfFile(ShippedRobotPath("ets7")), {}, {}};
  setup.task.kind = TaskKind::kPose;
  // The target satellite: a 1 m cube of 410 kg held 0.5 m beyond the tool point, released.
  Payload target;
  target.name = "target";
  target.frame = "tool";
  target.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  target.mass_properties.mass = 410.0;
  target.mass_properties.inertia = Eigen::Matrix3d::Identity() * 410.0 * 2.0 / 12.0;
  target.release_time = 1.5;
  // A 40 kg box floating by link 6, grasped at 3 s (it drifts until then), released at 6 s.
  Payload box = Box(false);
  box.frame = "link6";
  box.grasp_time = 3.0;
  box.release_time = 6.0;
  setup.payloads = {target, box};
  return setup;
}

TEST(MujocoPlant, Ets7ReleasingGraspingAndReleasingFollowsTheSimbodyTrajectory) {
  const RobotSetup setup = Ets7WithPayloads();
  Eigen::VectorXd q0 = setup.robot.DefaultQ(), v0(12);
  q0.tail(6) << 0.1, -0.4, 0.6, 0.2, -0.3, 0.5;
  v0 << 0.01, -0.02, 0.015, 0.02, 0.01, -0.01, 0.05, -0.04, 0.03, 0.06, -0.05, 0.04;
  // ~0.05 N m: ETS-VII's unloaded wrist spins up under the paper robot's torques.
  const Trajectory simbody = Simulate(PlantEngine::kSimbody, setup, q0, v0, 0.002, 10.0);
  const Trajectory mujoco = Simulate(PlantEngine::kMujoco, setup, q0, v0, 0.002, 10.0);
  ASSERT_GE(mujoco.t.size(), 10000u);
  const Comparison c = Compare(simbody, mujoco);
  EXPECT_LT(c.q, 1e-9);
  EXPECT_LT(c.payload_pose, 1e-9);
  EXPECT_LT(c.mujoco_drift, 1e-9);
}

// Arms whose URDFs bolt them to world (the test arm with a held box, and other people's
// files), flown on a spacecraft of the caller's: both engines follow the same trajectory and
// conserve the momentum.
TEST(MujocoPlant, MountedArmsFollowTheSimbodyTrajectoryAndConserveMomentum) {
  for (const auto& [name, file] : MountedArms()) {
    SCOPED_TRACE(name);
    const RobotSetup setup =
        MakeSetup(Case{name, TaskKind::kPosition, name == "mounted" ? Load::kHeld : Load::kNone});
    const int n = setup.robot.num_joints();
    Eigen::VectorXd q0 = setup.robot.DefaultQ(), v0 = Eigen::VectorXd::Zero(6 + n);
    for (int i = 0; i < n; ++i) {
      q0[7 + i] = 0.3 * std::sin(1.0 + i);
      v0[6 + i] = 0.2 * std::cos(2.0 + i);
    }
    v0.head<6>() << 0.01, -0.02, 0.015, 0.02, 0.01, -0.01;
    // Torques scaled to each arm (the test torques are the paper robot's, N m): a light
    // wrist spins up fast, and the Kinova's links weigh 0.1-0.7 kg.
    const double scale = name == "mounted" ? 0.05 : name == "kinova" ? 0.0002 : 0.002;
    const Trajectory simbody = Simulate(PlantEngine::kSimbody, setup, q0, v0, scale, 2.0);
    const Trajectory mujoco = Simulate(PlantEngine::kMujoco, setup, q0, v0, scale, 2.0);
    ASSERT_GE(mujoco.t.size(), 2000u);
    const Comparison c = Compare(simbody, mujoco);
    EXPECT_LT(c.q, 1e-9);
    EXPECT_LT(c.simbody_drift, 1e-9);
    EXPECT_LT(c.mujoco_drift, 1e-9);
  }
}

TEST(MujocoPlant, AGraspWhileAnotherPayloadIsHeldFollowsTheSimbodyTrajectory) {
  RobotSetup setup = Ets7WithPayloads();
  setup.payloads[0].release_time.reset();  // the target stays held through the box's grasp
  setup.payloads[1].release_time.reset();
  Eigen::VectorXd q0 = setup.robot.DefaultQ(), v0(12);
  q0.tail(6) << 0.1, -0.4, 0.6, 0.2, -0.3, 0.5;
  v0 << 0.01, -0.02, 0.015, 0.02, 0.01, -0.01, 0.05, -0.04, 0.03, 0.06, -0.05, 0.04;
  const Trajectory simbody = Simulate(PlantEngine::kSimbody, setup, q0, v0, 0.002, 4.0);
  const Trajectory mujoco = Simulate(PlantEngine::kMujoco, setup, q0, v0, 0.002, 4.0);
  const Comparison c = Compare(simbody, mujoco);
  EXPECT_LT(c.q, 1e-9);  // the held target stays rigid through the impulse in both
  EXPECT_LT(c.payload_pose, 1e-9);
  EXPECT_LT(c.mujoco_drift, 1e-9);
}

/// Fires `plant`'s event `name` on `context` as the simulator would: the handler reads the
/// pre-event context and writes a copy of the state, which is then committed.
void FireEvent(const LeafBlock& plant, const std::string& name, Context& context) {
  const auto event = std::find_if(plant.events().begin(), plant.events().end(),
                                  [&name](const Event& e) { return e.name == name; });
  ASSERT_NE(event, plant.events().end()) << name;
  Eigen::VectorXd x = context.continuous_state(plant), d = context.discrete_state(plant);
  StateUpdate next(&plant, x.data(), d.data());
  event->handler(context.block_context(plant), next);
  context.mutable_continuous_state(plant) = x;
  context.mutable_discrete_state(plant) = d;
}

TEST(MujocoPlant, AReleaseGivesTheArmNoImpulseAndThePayloadCarriesItsMomentumOn) {
  for (const RobotSetup& setup : {Ets7WithPayloads(), PlanarSetup(
                                                          [] {
                                                            RobotParameters p =
                                                                RobotParameters::Paper();
                                                            p.payload_mass = 505.0;
                                                            return p;
                                                          }(),
                                                          0.5)}) {
    const std::string payload = setup.payloads[0].name;
    const MujocoPlant plant("plant", setup);
    auto context = plant.CreateDefaultContext();
    std::mt19937 rng(11);
    Eigen::VectorXd q = setup.robot.DefaultQ(), v = UniformVector(plant.num_v(), 0.3, rng);
    q.tail(plant.num_joints()) += UniformVector(plant.num_joints(), 0.5, rng);
    context->mutable_continuous_state() = plant.MakeContinuousState(q, v);
    context->FixInput(0, UniformVector(plant.num_joints(), 20.0, rng));
    const Eigen::VectorXd h = context->Eval(plant.output("momentum"));
    const Eigen::VectorXd twists = context->Eval(plant.output("payload_velocities"));
    const Eigen::VectorXd poses = context->Eval(plant.output("payload_poses"));
    const double energy = context->Eval(plant.output("kinetic_energy"))[0];
    ASSERT_TRUE(HeldFlag(plant, payload).Get(context->block_context(plant)));
    FireEvent(plant, "release_" + payload, *context);
    EXPECT_FALSE(HeldFlag(plant, payload).Get(context->block_context(plant)));
    // The arm's q and v are untouched: no impulse, only its load is gone.
    EXPECT_EQ(Eigen::VectorXd(context->Eval(plant.output("q"))), q) << payload;
    EXPECT_EQ(Eigen::VectorXd(context->Eval(plant.output("v"))), v) << payload;
    // The payload leaves where it was with its frame's twist, so robot plus payload keep
    // their momentum and kinetic energy through the release.
    EXPECT_LT((context->Eval(plant.output("payload_poses")) - poses).norm(), 1e-14) << payload;
    EXPECT_LT((context->Eval(plant.output("payload_velocities")) - twists).norm(), 1e-13)
        << payload;
    EXPECT_LT(RelativeError(context->Eval(plant.output("momentum")), h), 1e-13) << payload;
    EXPECT_NEAR(context->Eval(plant.output("kinetic_energy"))[0], energy, 1e-12 * energy);
  }
}

// ---------------------------------------------------------------- contexts, allocation, errors

TEST(MujocoPlant, DerivativesAndOutputsDoNotAllocateAfterTheFirstEvaluation) {
  for (const RobotSetup& setup : {Ets7WithPayloads(), PlanarSetup(RobotParameters::Paper(), 0.5),
                                  MakeSetup(Case{"planar3", TaskKind::kPose, Load::kFree})}) {
    const MujocoPlant plant("plant", setup);
    auto context = plant.CreateDefaultContext();
    context->FixInput(0, Eigen::VectorXd::Constant(plant.num_joints(), 0.3));
    Eigen::VectorXd x = context->continuous_state(), xdot(x.size());
    const auto evaluate_everything = [&] {
      context->CalcTimeDerivatives(xdot);
      for (int i = 0; i < plant.num_outputs(); ++i) context->Eval(plant.output(i));
    };
    evaluate_everything();
    const long before = testing::allocation_count();
    for (int step = 1; step <= 20; ++step) {
      x.segment(plant.num_q(), plant.num_v()).array() += 1e-3;  // moving
      context->SetTimeAndContinuousState(1e-3 * step, x.data());
      evaluate_everything();
    }
    EXPECT_EQ(testing::allocation_count() - before, 0) << setup.robot.bodies()[0].name;
    EXPECT_TRUE(xdot.allFinite());
  }
}

TEST(MujocoPlant, ASimulationThroughAReleaseAndAGraspDoesNotAllocate) {
  const RobotSetup setup = Ets7WithPayloads();
  DiagramBuilder builder("rig");
  auto& torque =
      builder.Add<TimeFunctionSource>("torque", 6, [](double t, Eigen::Ref<Eigen::VectorXd> u) {
        ArbitraryTorques(t, u);
        u *= 0.002;
      });
  auto& plant = builder.Add<MujocoPlant>("plant", setup);
  builder.Connect(torque.output("y"), plant.input("u"));
  const std::unique_ptr<Diagram> diagram = builder.Build();
  Simulator simulator(*diagram);
  ASSERT_TRUE(simulator.AdvanceTo(0.1).reached_end());  // warm-up
  const long before = testing::allocation_count();
  ASSERT_TRUE(simulator.AdvanceTo(3.5).reached_end());  // target released, box grasped
  EXPECT_EQ(testing::allocation_count() - before, 0);
  const BlockContext& c = simulator.context().block_context(plant);
  EXPECT_FALSE(HeldFlag(plant, "target").Get(c));
  EXPECT_TRUE(HeldFlag(plant, "box").Get(c));
}

TEST(MujocoPlant, ContextsAreIndependent) {
  const RobotSetup setup = MakeSetup(Case{"ets7", TaskKind::kPose, Load::kHeld});
  const MujocoPlant plant("plant", setup);
  auto a = plant.CreateDefaultContext();
  auto b = plant.CreateDefaultContext();
  std::mt19937 rng(5);
  Eigen::VectorXd q = setup.robot.DefaultQ(), v = UniformVector(12, 0.5, rng);
  q.tail(6) = UniformVector(6, 1.0, rng);
  const Eigen::VectorXd u = UniformVector(6, 5.0, rng);
  for (Context* c : {a.get(), b.get()}) {
    c->mutable_continuous_state() = plant.MakeContinuousState(q, v);
    c->FixInput(0, u);
  }
  HeldFlag(plant, "box").Set(*b, false);  // b: let go (it flies with its frame's twist)
  const Eigen::VectorXd qdd_a = a->Eval(plant.output("qdd_m"));
  const Eigen::VectorXd qdd_b = b->Eval(plant.output("qdd_m"));
  EXPECT_GT((qdd_a - qdd_b).norm(), 1e-3);  // the held box loads the arm
  a->SetTime(0.25);
  EXPECT_EQ(a->Eval(plant.output("qdd_m")), qdd_a);
  // Held again at another pose: other dynamics; back at its pose: the same numbers.
  const StateGroup& hold = plant.state_group("hold_box");
  const Eigen::VectorXd at = hold.Get(b->block_context(plant));
  HeldFlag(plant, "box").Set(*b, true);
  hold.Mutable(*b) =
      PoseVector(AxisAnglePose(Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0, 0, 0.4)));
  EXPECT_GT((b->Eval(plant.output("qdd_m")) - qdd_a).norm(), 1e-3);
  hold.Mutable(*b) = at;
  EXPECT_LT(RelativeError(b->Eval(plant.output("qdd_m")), qdd_a), 1e-14);
}

TEST(MujocoPlant, BadConstructionIsNamed) {
  const RobotSetup paper = PlanarSetup(RobotParameters::Paper());
  EXPECT_THAT([&] { MujocoPlant plant("plant", paper, Eigen::VectorXd::Zero(4)); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "MujocoPlant 'plant': the initial q must be finite of size 5, got 4 entries")));
  RobotSetup bad_payload = paper;
  bad_payload.payloads.push_back(Payload::PointMass("rock", "tool", -3.0));
  EXPECT_THAT([&] { MujocoPlant plant("plant", bad_payload); },
              ::testing::ThrowsMessage<RobotModelError>(
                  ::testing::StrEq("payload 'rock': mass must be > 0, got -3")));
  // On a planar base, a payload that will fly free must turn about the plane normal.
  RobotSetup tilted = paper;
  Payload box = Box(true);
  box.pose = AxisAnglePose(Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d::Zero());
  box.release_time = 1.0;
  tilted.payloads.push_back(box);
  EXPECT_THAT([&] { MujocoPlant plant("plant", tilted); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "MujocoPlant 'plant': on a planar base, payload 'box': its z axis must be along "
                  "the plane normal (it may fly free)")));
  box.release_time.reset();  // held for ever: fine
  tilted.payloads = {box};
  EXPECT_NO_THROW(MujocoPlant("plant", tilted));
  const MujocoPlant plant("plant", paper);
  EXPECT_THAT([&] { plant.MakeContinuousState(Eigen::VectorXd(4), Eigen::VectorXd(5)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("MakeContinuousState needs q and v of sizes 5 and 5, got 4 and 5")));
}

/// Throws a SimulationFailure of outcome kNumericalFailure whose message has `text`.
::testing::Matcher<std::function<void()>> FailsNumerically(const std::string& text) {
  return ::testing::Throws<SimulationFailure>(::testing::AllOf(
      ::testing::Property(&SimulationFailure::outcome, SimulationOutcome::kNumericalFailure),
      ::testing::Property(&SimulationFailure::what, HasSubstr(text))));
}

TEST(MujocoPlant, NumericalTroubleIsANumericalFailure) {
  RobotSetup setup = MakeSetup(Case{"ets7", TaskKind::kPose, Load::kNone});
  {
    const MujocoPlant plant("plant", setup);
    auto context = plant.CreateDefaultContext();
    Eigen::VectorXd x = context->continuous_state();
    x.head<4>().setZero();  // no attitude
    context->mutable_continuous_state() = x;
    EXPECT_THAT([&] { context->Eval(plant.output("ee_pose")); },
                FailsNumerically("output 'plant.ee_pose' failed: the base quaternion is zero"));
  }
  // A last link of 1e-20 kg that only carries a payload: once it lets go, MuJoCo's
  // factorization of the mass matrix meets a pivot below mjMINVAL and warns.
  const int last = static_cast<int>(setup.robot.bodies().size()) - 1;
  MassProperties feather = setup.robot.bodies()[last].mass_properties;
  feather.mass = 1e-20;
  feather.inertia = Eigen::Matrix3d::Identity() * 1e-20;
  setup.robot.SetMassProperties(last, feather);
  setup.payloads = {Payload::PointMass("rock", "tool", 10.0, 0.1)};
  const MujocoPlant plant("plant", setup);
  auto context = plant.CreateDefaultContext();
  context->FixInput(0, Eigen::VectorXd::Constant(6, 1.0));
  EXPECT_TRUE(context->Eval(plant.output("qdd_m")).allFinite());  // held: fine
  HeldFlag(plant, "rock").Set(*context, false);
  const bool logged_before = std::filesystem::exists("MUJOCO_LOG.TXT");
  ::testing::internal::CaptureStdout();
  EXPECT_THAT([&] { context->Eval(plant.output("qdd_m")); },
              FailsNumerically("MuJoCo: Inertia matrix is too close to singular"));
  // Reported once, as the failure: MuJoCo's default handler prints nothing, logs nothing.
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  if (!logged_before) {
    EXPECT_FALSE(std::filesystem::exists("MUJOCO_LOG.TXT"));
  }
}

TEST(MujocoPlant, PlantsBuiltOnSeveralThreadsAtOnceAgree) {
  // `iac run` builds its experiments' plants on threads: MuJoCo's loads are serialized.
  const RobotSetup setup = Ets7WithPayloads();
  const auto qdd = [&setup] {
    const MujocoPlant plant("plant", setup);
    auto context = plant.CreateDefaultContext();
    context->FixInput(0, Eigen::VectorXd::Constant(6, 0.5));
    return Eigen::VectorXd(context->Eval(plant.output("qdd_m")));
  };
  const Eigen::VectorXd alone = qdd();
  std::vector<Eigen::VectorXd> results(4 * 8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&results, &qdd, t] {
      for (int i = 0; i < 8; ++i) results[8 * t + i] = qdd();
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const Eigen::VectorXd& r : results) EXPECT_EQ(r, alone);
}

}  // namespace
}  // namespace iac
