#include "diagrams/scenario/robot_cache.h"

#include "framework/number_text.h"

namespace iac {

namespace {

/// What makes two scenarios' robots the same: the file, the end effector, the base's mass
/// and inertia overrides (exact digits).
std::string Key(const Scenario& scenario, const PathPolicy& policy) {
  const Scenario::Robot& robot = scenario.robot;
  std::string key = ScenarioRobotFile(scenario, policy) + '\n' + robot.end_effector + '\n';
  if (robot.base_mass) key += NumberText(*robot.base_mass);
  key += '\n';
  if (robot.base_inertia) {
    for (int i = 0; i < 9; ++i) key += NumberText(robot.base_inertia->data()[i]) + ' ';
  }
  key += '\n';
  const auto append = [&key](const double* values, int count) {
    for (int i = 0; i < count; ++i) key += NumberText(values[i]) + ' ';
  };
  if (const auto& m = robot.mount) {  // every number of the mount, and its base
    key += NumberText(m->mass) + (m->base == BaseKind::kPlanar ? " planar " : " free ");
    append(m->inertia.data(), 9);
    for (const Eigen::Vector3d* v : {&m->size, &m->position, &m->rpy, &m->plane_normal}) {
      append(v->data(), 3);
    }
  }
  return key;
}

}  // namespace

std::shared_ptr<const RobotModel> RobotCache::Load(const Scenario& scenario,
                                                   const PathPolicy& policy) {
  const std::string key = Key(scenario, policy);
  const std::lock_guard<std::mutex> lock(mutex_);  // held while loading: each file once
  if (auto it = robots_.find(key); it != robots_.end()) return it->second;
  auto robot = std::make_shared<const RobotModel>(LoadScenarioRobot(scenario, policy));
  ++loads_;
  return robots_.emplace(key, std::move(robot)).first->second;
}

int RobotCache::loads() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return loads_;
}

}  // namespace iac
