#pragma once

// Test helper for the computed-torque laws beyond the paper's robot: ETS-VII (free base,
// 6 joints, pose task k = 6) carrying the 410 kg target, and the redundant 3-link planar arm
// (planar base, n = 3 > k = 2) carrying 200 kg, each at a generic moving state, with the
// true plant (Simbody) as the oracle of what a torque does.

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/context.h"
#include "plant/model/reduced_dynamics.h"
#include "plant/model/robot_setup.h"
#include "plant/model/task_kinematics.h"
#include "plant/simbody/simbody_model.h"
#include "plant/simbody/simbody_plant.h"
#include "plant/urdf/shipped_robots.h"
#include "plant/urdf/urdf_loader.h"

namespace iac::testing {

/// A shipped robot with one payload held on "tool" at `hold` (m, tool frame).
inline RobotSetup ShippedSetup(const std::string& robot, TaskKind task, double payload_mass,
                               const Eigen::Vector3d& hold, double payload_inertia) {
  RobotSetup setup{LoadUrdfFile(RobotFile(robot)), {}, {}};
  setup.task.kind = task;
  setup.task.frame = "tool";
  if (payload_mass > 0) {
    Payload payload;
    payload.name = "payload";
    payload.frame = "tool";
    payload.pose.translation() = hold;
    payload.mass_properties.mass = payload_mass;
    payload.mass_properties.inertia = payload_inertia * Eigen::Matrix3d::Identity();
    setup.payloads.push_back(payload);
  }
  setup.Validate();
  return setup;
}

/// ETS-VII with the target satellite (a 1 m cube, 0.5 m beyond the tool) and a pose task.
inline RobotSetup Ets7(double target_mass = 410.0) {
  return ShippedSetup("ets7", TaskKind::kPose, target_mass, Eigen::Vector3d(0, 0, 0.5),
                      target_mass / 6.0);
}

/// The 3-link planar arm with a point-like payload at the tool and a planar position task.
inline RobotSetup Planar3(double payload_mass = 200.0) {
  return ShippedSetup("planar3", TaskKind::kPlanarPosition, payload_mass, Eigen::Vector3d::Zero(),
                      1e-6);
}

/// A moving state away from the zero configuration: the base turned and drifting, every
/// joint bent and turning, so that every velocity term matters.
struct MovingState {
  explicit MovingState(const RobotModel& robot) : q(robot.DefaultQ()) {
    const int n = robot.num_joints();
    const int nbq = robot.num_q() - n;
    if (nbq == 7) {
      q.head<4>() = Eigen::Vector4d(0.9, 0.1, -0.2, 0.3).normalized();
      q.segment<3>(4) << 0.2, -0.1, 0.3;
    } else {
      q.head(nbq) = Eigen::Vector3d(0.1, 0.2, -0.3);
    }
    v = Eigen::VectorXd::LinSpaced(robot.num_v(), -0.05, 0.06);
    for (int i = 0; i < n; ++i) q(nbq + i) = 0.3 + 0.25 * i * (i % 2 ? -1 : 1);
  }
  Eigen::VectorXd q, v;
};

/// What torques u do to the true robot at (q, v).
struct SpatialOracle {
  SpatialOracle(const RobotSetup& truth, const MovingState& state)
      : plant("plant", truth), context(plant.CreateDefaultContext()) {
    context->mutable_continuous_state(plant) = plant.MakeContinuousState(state.q, state.v);
  }
  struct Response {
    Eigen::VectorXd qdd_m, xdd_s, Xdd;  ///< joint, base and task accelerations
  };
  Response Apply(const Eigen::VectorXd& u) {
    context->FixInput(plant.input("u"), u);
    return {context->Eval(plant.output("qdd_m")), context->Eval(plant.output("xdd_s")),
            context->Eval(plant.output("ee_acceleration"))};
  }
  SimbodyPlant plant;
  std::unique_ptr<Context> context;
};

/// The exact reduced dynamics H_m, V_m (eq. 46) and task kinematics at `state`.
struct ExactModel {
  ExactModel(const RobotSetup& truth, const MovingState& state)
      : model(truth),
        dynamics(ReducedDynamics::Sized(model.num_base_v(), model.num_joints())),
        kinematics(TaskKinematics::Sized(truth.task.kind, model.num_base_v(), model.num_joints())) {
    DynamicsModelData data = model.MakeData();
    model.CalcReducedDynamics(data, state.q, state.v, &dynamics);
    model.CalcTaskKinematics(data, state.q, state.v, &kinematics);
  }
  Eigen::VectorXd H() const { return dynamics.H_m.reshaped(); }
  SimbodyModel model;
  ReducedDynamics dynamics;
  TaskKinematics kinematics;
};

/// A task acceleration command of k rows, none of them zero.
inline Eigen::VectorXd SomeCommand(int k) { return Eigen::VectorXd::LinSpaced(k, 0.3, -0.4); }

}  // namespace iac::testing
