#include "cli/robot_command.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "cli/usage_error.h"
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
  return {robot, [options] { return DescribeRobot(*options); }};
}

}  // namespace iac::cli
