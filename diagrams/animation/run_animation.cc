#include "diagrams/animation/run_animation.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "diagrams/animation/animation_bodies.h"
#include "diagrams/run/run_log_columns.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/yaml/input_error.h"
#include "framework/number_text.h"
#include "plant/model/robot_model_error.h"

namespace iac {
namespace {

namespace fs = std::filesystem;
using Scene = AnimationScene;

/// A point of the task's coordinates (2 or 3 numbers) as a 3-D point in their frame.
Eigen::Vector3d Spatial(const Eigen::VectorXd& point) {
  return point.size() == 2 ? Eigen::Vector3d(point[0], point[1], 0) : Eigen::Vector3d(point);
}

/// Rebuilds the frames of a run from its log: the kinematics of each row, checked.
class FrameBuilder {
 public:
  FrameBuilder(const Scenario& scenario, const RobotSetup& setup, const RunLogColumns& columns,
               const std::string& csv_path)
      : scenario_(scenario), setup_(setup), columns_(columns), csv_path_(csv_path) {
    const bool planar_base = setup.robot.base_kind() == BaseKind::kPlanar;
    if (planar_base) X_DW_ = setup.robot.base_pose().inverse();
    if (planar_base && setup.task.kind == TaskKind::kPlanarPosition)
      X_WK_ = setup.robot.base_pose();
  }

  /// A point of the task's coordinates in the scene's frame D.
  Eigen::Vector3d InScene(const Eigen::VectorXd& task_point) const {
    return X_DW_ * (X_WK_ * Spatial(task_point));
  }

  Scene::Frame Frame(const LogTable& log, int row, const Scene::Frame* previous) const {
    Scene::Frame frame;
    frame.t = columns_.Time(log, row);
    if (previous != nullptr && !(frame.t > previous->t))
      Fail(row, frame.t, "t is not after the previous row's " + NumberText(previous->t) + " s");
    const Eigen::VectorXd q = columns_.RobotQ(log, row);
    for (const Eigen::Isometry3d& X_WB : setup_.robot.BodyPoses(q))
      frame.poses.push_back(Scene::Pose::Of(X_DW_ * X_WB));
    for (int i = 0; i < static_cast<int>(setup_.payloads.size()); ++i)
      frame.poses.push_back(Scene::Pose::Of(X_DW_ * columns_.PayloadPose(log, row, i)));
    frame.visible.assign(frame.poses.size(), true);
    const Eigen::Vector3d p_WT =
        (setup_.robot.FramePose(setup_.task_frame_name(), q) * setup_.task.offset).translation();
    const Eigen::VectorXd logged = columns_.TaskPosition(log, row);
    CheckTaskPosition(row, frame.t, (X_WK_.inverse() * p_WT).head(logged.size()), logged);
    const Eigen::VectorXd desired = columns_.DesiredPosition(log, row);
    frame.end_effector = Scene::Point(X_DW_ * p_WT);
    frame.desired = Scene::Point(InScene(desired));
    frame.tracking_error = (logged - desired).norm();
    return frame;
  }

 private:
  [[noreturn]] void Fail(int row, double t, const std::string& what) const {
    // Line 1 is the header; LogTable rows follow one a line.
    throw InputError(csv_path_, 0, 0, "",
                     "line " + std::to_string(row + 2) + " (t = " + NumberText(t) + " s): " + what);
  }

  void CheckTaskPosition(int row, double t, const Eigen::VectorXd& kinematics,
                         const Eigen::VectorXd& logged) const {
    const double distance = (kinematics - logged).norm();
    if (distance <= RunAnimation::kEndEffectorTolerance) return;
    Fail(row, t,
         "the task position by forward kinematics of the logged base pose and joint angles is " +
             VectorText(kinematics) + " m, the log has " + VectorText(logged) +
             " m: " + NumberText(distance) + " m apart, more than " +
             NumberText(RunAnimation::kEndEffectorTolerance) + " m. The CSV is not a run of " +
             "the scenario '" + scenario_.name + "' (robot '" + scenario_.robot.urdf +
             "') beside it: run both again with `iac run`");
  }

  const Scenario& scenario_;
  const RobotSetup& setup_;
  const RunLogColumns& columns_;
  const std::string& csv_path_;
  Eigen::Isometry3d X_DW_ = Eigen::Isometry3d::Identity();  // the scene's frame D from W
  Eigen::Isometry3d X_WK_ = Eigen::Isometry3d::Identity();  // the task coordinates' frame K
};

const char* SegmentName(Scenario::Segment::Kind kind) {
  return kind == Scenario::Segment::Kind::kLine  ? "line"
         : kind == Scenario::Segment::Kind::kArc ? "arc"
                                                 : "hold";
}

std::vector<Scene::Marker> Markers(const Scenario& scenario, const RobotSetup& setup) {
  std::vector<Scene::Marker> markers;
  double start = 0;
  for (size_t i = 0; i < scenario.path.segments.size(); ++i) {
    if (i > 0) markers.push_back({SegmentName(scenario.path.segments[i].kind), start});
    start += scenario.path.segments[i].duration;
  }
  for (const Payload& payload : setup.payloads) {
    const std::string suffix = setup.payloads.size() > 1 ? " " + payload.name : "";
    if (payload.grasp_time) markers.push_back({"grasp" + suffix, *payload.grasp_time});
    if (payload.release_time) markers.push_back({"release" + suffix, *payload.release_time});
  }
  return markers;
}

void RequireFile(const std::string& path, const std::string& hint) {
  if (!fs::is_regular_file(path)) throw InputError(path, 0, 0, "", "no such file (" + hint + ")");
}

}  // namespace

std::string RunAnimation::ScenarioPathFor(const std::string& csv_path) {
  return fs::path(csv_path).replace_extension(".scenario.yaml").string();
}

MeshFolders RunAnimation::MeshFoldersOf(const Scenario& scenario, const PathPolicy& policy,
                                        const std::map<std::string, std::string>& packages) {
  MeshFolders folders;
  folders.allow_any_path = policy.allow_any_path;
  folders.urdf_folder = fs::path(ScenarioRobotFile(scenario, policy)).parent_path().string();
  for (const auto& [name, folder] : scenario.robot.packages) {
    folders.packages[name] = (fs::path(scenario.directory) / folder).string();
  }
  for (const auto& [name, folder] : packages) folders.packages[name] = folder;
  return folders;
}

AnimationScene RunAnimation::Read(const std::string& csv_path, const PathPolicy& policy,
                                  const std::map<std::string, std::string>& packages) {
  const std::string scenario_path = ScenarioPathFor(csv_path);
  RequireFile(csv_path, "`iac run NAME --out DIR` writes DIR/NAME.csv");
  RequireFile(scenario_path, "`iac run` writes it beside the run's CSV " + csv_path);
  const Scenario scenario = ScenarioReader::ReadFile(scenario_path, YamlOverrides(), policy);
  try {
    const MeshFolders meshes = MeshFoldersOf(scenario, policy, packages);
    return FromLog(scenario, *ScenarioRobot(scenario, policy), LogTable::ReadCsv(csv_path),
                   csv_path, &meshes);
  } catch (const std::runtime_error& e) {  // LogTable's, which names the file and line
    throw std::invalid_argument(e.what());
  }
}

AnimationScene RunAnimation::FromLog(const Scenario& scenario, const RobotModel& robot,
                                     const LogTable& log, const std::string& csv_path,
                                     const MeshFolders* meshes) {
  const RobotSetup setup = TrueSetup(scenario, robot);
  const RunLogColumns columns(log, setup, csv_path);
  const FrameBuilder builder(scenario, setup, columns, csv_path);
  Scene scene;
  scene.title = scenario.name + (scenario.description.empty() ? "" : ": " + scenario.description);
  scene.planar = robot.base_kind() == BaseKind::kPlanar;
  std::optional<MeshLibrary> library;
  if (meshes != nullptr) library.emplace(*meshes);
  scene.bodies = AnimationBodies::OfRobot(robot, library ? &*library : nullptr);
  if (library) scene.warnings = library->warnings();
  const double payload_edge = 2 * AnimationBodies::ArmThickness(scene.bodies);
  for (const Payload& payload : setup.payloads)
    scene.bodies.push_back(AnimationBodies::OfPayload(payload, payload_edge));
  for (int row = 0; row < log.num_rows() && columns.Finite(log, row); ++row)
    scene.frames.push_back(
        builder.Frame(log, row, scene.frames.empty() ? nullptr : &scene.frames.back()));
  if (scene.frames.empty()) {
    throw InputError(
        csv_path, 0, 0, "",
        log.num_rows() == 0 ? "has no rows" : "line 2: its first row has a NaN or infinite value");
  }
  for (const Scenario::Obstacle& obstacle : scenario.path.obstacles)
    scene.obstacles.push_back({Scene::Point(builder.InScene(obstacle.center)), obstacle.radius});
  scene.markers = Markers(scenario, setup);
  return scene;
}

}  // namespace iac
