#include "cli/robot_command.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "cli/usage_error.h"
#include "framework/number_text.h"
#include "plant/model/robot_setup.h"
#include "plant/robot_report.h"
#include "plant/urdf/shipped_robots.h"
#include "plant/urdf/urdf_loader.h"

namespace iac::cli {
namespace {

/// Numbers separated by commas or spaces, e.g. "0, 2.0944".
Eigen::VectorXd ParseNumbers(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::string field;
  std::istringstream fields(text);
  while (fields >> field) {
    std::istringstream parts(field);
    for (std::string part; std::getline(parts, part, ',');) {
      if (part.empty()) continue;
      char* end = nullptr;
      const double value = std::strtod(part.c_str(), &end);
      if (end == part.c_str() || *end != '\0' || !std::isfinite(value)) {
        throw UsageError(option + ": expected numbers, got '" + part + "'");
      }
      values.push_back(value);
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

/// The spacecraft of --mount-mass (none without it), its inertia and the root's position.
std::optional<UrdfMount> MountOf(const RobotCommandOptions& options) {
  if (options.mount_mass == 0.0) {
    if (!options.mount_inertia.empty() || !options.mount_position.empty()) {
      throw UsageError("--mount-inertia and --mount-position need --mount-mass");
    }
    return std::nullopt;
  }
  if (!(options.mount_mass > 0.0)) {
    throw UsageError("--mount-mass: expected a mass > 0 (kg), got " +
                     NumberText(options.mount_mass));
  }
  UrdfMount mount;
  mount.spacecraft.mass = options.mount_mass;
  // Default: a uniform 1 m cube of that mass.
  mount.spacecraft.inertia = Eigen::Matrix3d::Identity() * options.mount_mass / 6.0;
  if (!options.mount_inertia.empty()) {
    const Eigen::VectorXd moments = ParseNumbers("--mount-inertia", options.mount_inertia);
    if (moments.size() != 3) {
      throw UsageError("--mount-inertia: expected IXX,IYY,IZZ (3 numbers, kg m^2), got " +
                       std::to_string(moments.size()));
    }
    mount.spacecraft.inertia = moments.asDiagonal();
  }
  if (!options.mount_position.empty()) {
    const Eigen::VectorXd position = ParseNumbers("--mount-position", options.mount_position);
    if (position.size() != 3) {
      throw UsageError("--mount-position: expected X,Y,Z (3 numbers, m), got " +
                       std::to_string(position.size()));
    }
    mount.pose.translation() = position;
  }
  return mount;
}

/// IAC flies an arm: a robot without a moving joint on its chain is a UsageError saying so.
void RequireMovingJoint(const RobotModel& robot, const std::string& file) {
  if (robot.num_joints() > 0) return;
  throw UsageError(file + ": the robot has no revolute, continuous or prismatic joint between " +
                   "its base '" + robot.bodies()[0].name + "' and its end effector '" +
                   robot.end_effector_frame().name +
                   "' (the links are one rigid body): IAC flies an arm, which needs at least "
                   "one moving joint");
}

TaskKind ParseTaskKind(const std::string& text) {
  for (TaskKind kind : {TaskKind::kPlanarPosition, TaskKind::kPosition, TaskKind::kPose}) {
    if (text == TaskKindName(kind)) return kind;
  }
  throw UsageError("--task: expected planar_position, position or pose, got '" + text + "'");
}

}  // namespace

int DescribeRobot(const RobotCommandOptions& options) {
  return ReadInput([&] {
    UrdfOptions urdf;
    urdf.end_effector = options.end_effector;
    urdf.mount = MountOf(options);
    RobotSetup setup{LoadUrdfFile(RobotFile(options.robot), urdf), {}, {}};
    RequireMovingJoint(setup.robot, RobotFile(options.robot));
    const bool planar = setup.robot.base_kind() == BaseKind::kPlanar;
    setup.task.kind = options.task.empty() ? (planar ? TaskKind::kPlanarPosition : TaskKind::kPose)
                                           : ParseTaskKind(options.task);
    Eigen::VectorXd q0 = setup.robot.DefaultQ();
    if (!options.joints.empty()) {
      const Eigen::VectorXd q_m = ParseNumbers("--q", options.joints);
      if (q_m.size() != setup.robot.num_joints()) {
        throw UsageError("--q: expected " + std::to_string(setup.robot.num_joints()) +
                         " joint values, got " + std::to_string(q_m.size()));
      }
      q0.tail(q_m.size()) = q_m;
    }
    std::cout << "robot " << RobotFile(options.robot) << "\n";
    WriteRobotReport(setup, q0, std::cout);
    return 0;
  });
}

Subcommand AddRobotCommand(CLI::App& iac) {
  auto* robot = iac.add_subcommand("robot", "summarize a robot model (URDF) before flying it");
  auto options = std::make_shared<RobotCommandOptions>();
  robot
      ->add_option("ROBOT", options->robot, "a shipped robot (paper, planar3, ets7) or a URDF file")
      ->required();
  robot->add_option("--end-effector", options->end_effector,
                    "the task link (default: the one leaf)");
  robot->add_option("--task", options->task, "planar_position, position or pose (default by base)");
  robot->add_option("--q", options->joints,
                    "joint angles for q0, comma-separated (default: zeros)");
  robot->add_option("--mount-mass", options->mount_mass,
                    "bolt the arm's root link to a spacecraft of this mass (kg)");
  robot->add_option("--mount-inertia", options->mount_inertia,
                    "the spacecraft's principal inertia IXX,IYY,IZZ (kg m^2; default: a 1 m "
                    "cube of its mass)");
  robot->add_option("--mount-position", options->mount_position,
                    "where the arm's root sits in the spacecraft frame X,Y,Z (m; default 0)");
  return {robot, [options] { return DescribeRobot(*options); }};
}

}  // namespace iac::cli
