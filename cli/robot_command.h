#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"

namespace iac::cli {

/// What `iac robot` summarizes.
struct RobotCommandOptions {
  std::string robot;         ///< a shipped robot's name or a URDF file
  std::string end_effector;  ///< the task link; empty: the URDF's one leaf
  std::string task;          ///< planar_position, position or pose; empty: by the base
  std::string joints;        ///< q_m for the report, comma- or space-separated; empty: zeros
  /// The arm bolted to a spacecraft of this mass (kg; 0: the file's own base), principal
  /// inertia (IXX,IYY,IZZ, kg m^2 about its centre) and root position (X,Y,Z, m).
  double mount_mass = 0.0;
  std::string mount_inertia;
  std::string mount_position;
};

/// `iac robot`: loads and validates the model, prints its summary (plant/robot_report.h).
/// A bad file or option is a UsageError.
int DescribeRobot(const RobotCommandOptions& options);

/// `iac robot ROBOT [--end-effector LINK] [--task KIND] [--q VALUES]`: DescribeRobot.
Subcommand AddRobotCommand(CLI::App& iac);

}  // namespace iac::cli
