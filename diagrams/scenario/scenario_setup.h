#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "diagrams/scenario/scenario.h"
#include "plant/model/robot_model.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// Where a scenario may read files from. A URDF path in a scenario is resolved relative to
/// the scenario's directory and must stay inside it (no absolute path, no ".." above it):
/// scenario files are data, and a shared one cannot make `iac run` read files elsewhere.
/// `allow_any_path` (the CLI's --allow-any-path) lifts the restriction. Shipped robots by
/// name are always allowed.
struct PathPolicy {
  bool allow_any_path = false;
};

/// `path` made absolute and weakly canonical (`..` and links resolved as far as it exists).
/// Throws std::invalid_argument "cannot resolve '<given>': <reason>" when the system cannot
/// (a file name over 255 bytes, say): a bad path in a file is an input error.
std::filesystem::path ResolvedPath(const std::filesystem::path& path, const std::string& given);

/// Whether `path` lies in the folder `directory`, both resolved (ResolvedPath).
bool IsInside(const std::filesystem::path& directory, const std::filesystem::path& path);

/// Whether robot.urdf names a shipped robot (plant/urdf/shipped_robots.h) rather than a file.
bool IsShippedRobotName(const std::string& urdf);

/// The URDF file of a scenario's robot (plant/urdf/shipped_robots.h for a name). Throws
/// std::invalid_argument "robot.urdf: '<path>' is outside the scenario's folder '<dir>' ..."
/// when the policy forbids the path.
std::string ScenarioRobotFile(const Scenario& scenario, const PathPolicy& policy = {});

/// The scenario's robot: its URDF with the base overrides (mass, inertia) applied. Throws
/// RobotModelError (from the URDF or the overrides) or std::invalid_argument (the path).
RobotModel LoadScenarioRobot(const Scenario& scenario, const PathPolicy& policy = {});

/// The scenario's robot: the one its reader loaded (Scenario::loaded_robot) while the
/// scenario's robot file, end effector, base overrides and folder are still those it was
/// loaded from; otherwise LoadScenarioRobot's, loaded now. Throws as LoadScenarioRobot.
std::shared_ptr<const RobotModel> ScenarioRobot(const Scenario& scenario,
                                                const PathPolicy& policy = {});

/// A payload of a scenario as the plant's Payload (plant/model/payload.h).
Payload ToPayload(const Scenario::PayloadSpec& spec);

/// The true robot: its payloads of mass > 0 with their schedules, and the task.
RobotSetup TrueSetup(const Scenario& scenario, const RobotModel& robot);
/// The controller's nominal model: the payloads it believes in (mass > 0), and the task.
RobotSetup NominalSetup(const Scenario& scenario, const RobotModel& robot);

/// q(0) (robot nq) and v(0) (robot nv) of the scenario (sizes checked by the reader).
Eigen::VectorXd InitialQ(const Scenario& scenario, const RobotModel& robot);
Eigen::VectorXd InitialV(const Scenario& scenario, const RobotModel& robot);

}  // namespace iac
