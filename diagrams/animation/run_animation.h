#pragma once

#include <map>
#include <string>

#include "diagrams/animation/animation_scene.h"
#include "diagrams/animation/mesh_library.h"
#include "diagrams/run/log_table.h"
#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"
#include "plant/model/robot_model.h"

namespace iac {

/// The AnimationScene of a finished run, rebuilt from the files `iac run` writes: the CSV
/// (diagrams/scenario/signal_groups.h; groups "tracking", "state" and, with payloads, "payloads")
/// and the resolved scenario beside it (NAME.scenario.yaml), which gives the robot, the
/// payloads, the task, the path and the obstacles.
///
/// The bodies (AnimationBodies): the robot's, then each payload of mass > 0, drawn all the
/// time (a released payload flies off on its logged pose). The poses: forward kinematics
/// of the RobotModel (RobotModel::BodyPoses) at the logged base q and joint angles, one
/// frame per CSV row. Each row's task position by that kinematics must equal the logged one
/// to kEndEffectorTolerance: a CSV and a scenario that do not belong together fail there.
/// The scene's frame: a planar robot's plane frame P (its plane is the floor z = 0), else W.
/// Markers: each later segment of the path at its start ("line", "arc", "hold") and each
/// payload's grasp and release ("grasp", "release"; with the payload's name when there are
/// several). A row with a NaN or infinite value (a run that diverged) ends the frames.
class RunAnimation {
 public:
  /// m: the largest distance allowed between the kinematics' task position and the log's.
  static constexpr double kEndEffectorTolerance = 1e-9;

  /// DIR/NAME.scenario.yaml for DIR/NAME.csv.
  static std::string ScenarioPathFor(const std::string& csv_path);

  /// The scene of the run logged in `csv_path` with the scenario ScenarioPathFor(csv_path).
  /// Throws std::invalid_argument (an InputError or a RobotModelError among them) naming the
  /// file and what is wrong: a missing file, a bad scenario or CSV, a column the animation
  /// needs, a row whose kinematics disagree with the log (its line and time).
  /// Its meshes are read from the folders of MeshFoldersOf(scenario, policy, packages).
  static AnimationScene Read(const std::string& csv_path, const PathPolicy& policy = {},
                             const std::map<std::string, std::string>& packages = {});

  /// The scene of `log`, read from `csv_path` (named in errors), of a run of `scenario` on
  /// `robot` (LoadScenarioRobot's). Throws as Read.
  /// The robot's meshes are read from `meshes` (none: every mesh is drawn as a capsule);
  /// what could not be drawn is in the scene's warnings.
  static AnimationScene FromLog(const Scenario& scenario, const RobotModel& robot,
                                const LogTable& log, const std::string& csv_path,
                                const MeshFolders* meshes = nullptr);

  /// Where the meshes of `scenario`'s robot are: its URDF's folder, its robot.packages
  /// (relative to its folder), then `packages` (the command line's --package-path, which
  /// win); any path when the policy allows it.
  static MeshFolders MeshFoldersOf(const Scenario& scenario, const PathPolicy& policy,
                                   const std::map<std::string, std::string>& packages);
};

}  // namespace iac
