#include "diagrams/scenario/scenario_setup.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "plant/urdf/shipped_robots.h"
#include "plant/urdf/urdf_loader.h"

namespace iac {

namespace fs = std::filesystem;

namespace {

Eigen::Isometry3d Pose(const Eigen::Vector3d& position, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = position;
  return X;
}

}  // namespace

bool IsShippedRobotName(const std::string& urdf) {
  for (const std::string& name : ShippedRobotNames()) {
    if (name == urdf) return true;
  }
  return false;
}

fs::path ResolvedPath(const fs::path& path, const std::string& given) {
  std::error_code error;
  fs::path resolved = fs::absolute(path, error);
  if (!error) resolved = fs::weakly_canonical(resolved, error);
  if (error) throw std::invalid_argument("cannot resolve '" + given + "': " + error.message());
  return resolved;
}

bool IsInside(const fs::path& directory, const fs::path& path) {
  return std::mismatch(directory.begin(), directory.end(), path.begin(), path.end()).first ==
         directory.end();
}

std::string ScenarioRobotFile(const Scenario& scenario, const PathPolicy& policy) {
  const std::string& urdf = scenario.robot.urdf;
  if (IsShippedRobotName(urdf)) return RobotFile(urdf);
  const fs::path given(urdf);
  const fs::path directory = ResolvedPath(scenario.directory, urdf);
  const fs::path resolved = ResolvedPath(directory / given, urdf);
  if (!policy.allow_any_path) {
    if (given.is_absolute() || !IsInside(directory, resolved)) {
      throw std::invalid_argument("robot.urdf: '" + urdf + "' is outside the scenario's folder '" +
                                  directory.string() +
                                  "' (scenario files may only read files in their own folder; "
                                  "pass --allow-any-path to allow it)");
    }
  }
  return resolved.string();
}

RobotModel LoadScenarioRobot(const Scenario& scenario, const PathPolicy& policy) {
  UrdfOptions options;
  options.end_effector = scenario.robot.end_effector;
  if (const auto& mount = scenario.robot.mount) {
    options.mount.emplace();
    options.mount->spacecraft =
        MassProperties{mount->mass, Eigen::Vector3d::Zero(), mount->inertia};
    options.mount->size = mount->size;
    options.mount->pose = Pose(mount->position, mount->rpy);
    options.mount->base = mount->base;
    options.mount->plane_normal = mount->plane_normal;
  }
  RobotModel robot = LoadUrdfFile(ScenarioRobotFile(scenario, policy), options);
  if (scenario.robot.base_mass || scenario.robot.base_inertia) {
    MassProperties base = robot.bodies()[0].mass_properties;
    if (scenario.robot.base_mass) base.mass = *scenario.robot.base_mass;
    if (scenario.robot.base_inertia) base.inertia = *scenario.robot.base_inertia;
    robot.SetMassProperties(0, base);
  }
  return robot;
}

namespace {

bool SameMount(const std::optional<Scenario::Mount>& a, const std::optional<Scenario::Mount>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->mass == b->mass && a->inertia == b->inertia && a->size == b->size &&
                a->position == b->position && a->rpy == b->rpy && a->base == b->base &&
                a->plane_normal == b->plane_normal);
}

bool SameSource(const Scenario::Robot& a, const Scenario::Robot& b) {
  return a.urdf == b.urdf && a.end_effector == b.end_effector && a.base_mass == b.base_mass &&
         a.base_inertia.has_value() == b.base_inertia.has_value() &&
         (!a.base_inertia || *a.base_inertia == *b.base_inertia) && SameMount(a.mount, b.mount);
}

}  // namespace

std::shared_ptr<const RobotModel> ScenarioRobot(const Scenario& scenario,
                                                const PathPolicy& policy) {
  const Scenario::LoadedRobot& loaded = scenario.loaded_robot;
  if (loaded.model != nullptr && loaded.directory == scenario.directory &&
      SameSource(loaded.from, scenario.robot)) {
    return loaded.model;
  }
  return std::make_shared<const RobotModel>(LoadScenarioRobot(scenario, policy));
}

Payload ToPayload(const Scenario::PayloadSpec& spec) {
  Payload p;
  p.name = spec.name;
  p.frame = spec.frame;
  p.pose = Pose(spec.position, spec.rpy);
  p.mass_properties.mass = spec.mass;
  p.mass_properties.center_of_mass = spec.center_of_mass;
  p.mass_properties.inertia = spec.inertia;
  p.grasp_time = spec.grasp_time;
  p.release_time = spec.release_time;
  return p;
}

namespace {

RobotSetup Setup(const Scenario& scenario, const RobotModel& robot,
                 const std::vector<Scenario::PayloadSpec>& payloads) {
  RobotSetup setup{robot, {}, {}};
  for (const Scenario::PayloadSpec& spec : payloads) {
    if (spec.mass > 0.0) setup.payloads.push_back(ToPayload(spec));
  }
  setup.task.kind = scenario.task.kind;
  setup.task.frame = scenario.task.frame;
  setup.task.offset = Pose(scenario.task.offset_position, scenario.task.offset_rpy);
  return setup;
}

}  // namespace

RobotSetup TrueSetup(const Scenario& scenario, const RobotModel& robot) {
  return Setup(scenario, robot, scenario.payloads);
}

RobotSetup NominalSetup(const Scenario& scenario, const RobotModel& robot) {
  RobotSetup setup = Setup(scenario, robot, scenario.controller.model_payloads);
  for (Payload& p : setup.payloads) {  // a model holds what it believes in, for ever
    p.grasp_time.reset();
    p.release_time.reset();
  }
  return setup;
}

Eigen::VectorXd InitialQ(const Scenario& scenario, const RobotModel& robot) {
  Eigen::VectorXd q = robot.DefaultQ();
  const int n = robot.num_joints(), nbq = robot.num_q() - n;
  if (scenario.robot.initial_base.size() == nbq) q.head(nbq) = scenario.robot.initial_base;
  if (scenario.robot.initial_joints.size() == n) q.tail(n) = scenario.robot.initial_joints;
  return q;
}

Eigen::VectorXd InitialV(const Scenario& scenario, const RobotModel& robot) {
  if (scenario.robot.initial_velocity.size() == robot.num_v()) {
    return scenario.robot.initial_velocity;
  }
  return Eigen::VectorXd::Zero(robot.num_v());
}

}  // namespace iac
