#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "diagrams/scenario/robot_cache.h"
#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/yaml/yaml_node.h"
#include "diagrams/yaml/yaml_overrides.h"
#include "plant/model/robot_model.h"

namespace iac {

/// Reads a scenario file (the format: scenarios/README.md) into a Scenario, fully resolved:
/// every default filled in and every size checked against the robot (whose URDF it loads),
/// so that nothing runs until the whole file is valid. Every mistake is an InputError at its
/// file:line:column and key path: an unknown key (with the valid ones), a wrong type, a
/// value out of range, a size that does not fit the robot or the task, a bad URDF.
/// `--set` overrides are applied to the YAML tree first and checked like the file's values;
/// an index into a list the file leaves at its default starts from the default
/// (`controller.gains.kp[1]=5` on a file without gains gives [4, 5]).
class ScenarioReader {
 public:
  /// The flat `--set` keys of earlier versions and the key paths they stand for, e.g.
  /// t_end -> duration, k0 -> adaptation.k0, payload_mass -> payloads[0].mass.
  static const std::map<std::string, std::string>& Aliases();

  /// One read: the file parsed once, the overrides applied on its tree, the robot loaded
  /// once (through `robots`, or a cache of this read's own) and carried in the result
  /// (Scenario::robot_model). Only an override that indexes into a list the file leaves at
  /// its default makes the reader resolve the file without the overrides first, to find
  /// that default (the robot is not loaded again).
  static Scenario ReadFile(const std::string& path,
                           const YamlOverrides& overrides = YamlOverrides(),
                           const PathPolicy& policy = {}, RobotCache* robots = nullptr);
  /// The same for `text`, read as the file `source` in folder `directory`.
  static Scenario ReadText(const std::string& text, const std::string& source,
                           const std::string& directory,
                           const YamlOverrides& overrides = YamlOverrides(),
                           const PathPolicy& policy = {}, RobotCache* robots = nullptr);

 private:
  ScenarioReader(const PathPolicy& policy, RobotCache& robots)
      : policy_(policy), robots_(&robots) {}
  /// `tree` with `overrides` applied, its defaults (for an index into a list the tree lacks)
  /// read from the tree resolved without them, only when one is needed.
  static void ApplyOverrides(YAML::Node& tree, const std::string& source,
                             const std::string& directory, const YamlOverrides& overrides,
                             const PathPolicy& policy, RobotCache& robots);
  Scenario Read(const YamlNode& root, const std::string& directory);
  void ReadRobot(const YamlNode& node);
  static Scenario::Mount ReadMount(const YamlNode& node);
  void ReadPackages(const YamlNode& node);
  void ReadInitial(const YamlNode& node);
  std::vector<Scenario::PayloadSpec> ReadPayloads(const YamlNode& node) const;
  Scenario::PayloadSpec ReadPayload(const YamlNode& node) const;
  void ReadTask(const YamlNode& node);
  void ReadPath(const YamlNode& node);
  /// A segment of the path, which is at `at` (task coordinates) where it starts.
  Scenario::Segment ReadSegment(const YamlNode& node, const Eigen::VectorXd& at) const;
  /// The task frame's pose at t = 0 (the robot's initial state as read so far), in W, or in
  /// the plane frame for a planar base: where a path without `start` starts.
  Eigen::Isometry3d InitialTaskPose() const;
  void ReadController(const YamlNode& node);
  void ReadControllerLaw(const YamlNode& map);
  void ReadAdaptation(const YamlNode& node);
  void ReadIntegrator(const YamlNode& node);
  void ReadLogging(const YamlNode& node);
  void Resolve(const YamlNode& root);
  /// Task coordinates: 2 numbers for a planar task, 3 otherwise.
  Eigen::VectorXd TaskPoint(const YamlNode& node) const;
  Eigen::Vector4d UnitQuaternion(const YamlNode& node) const;
  int n() const { return robot_->num_joints(); }
  int k() const { return TaskDimension(scenario_.task.kind); }

  PathPolicy policy_;
  RobotCache* robots_;
  Scenario scenario_;
  std::shared_ptr<const RobotModel> robot_;
};

}  // namespace iac
