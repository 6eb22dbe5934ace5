#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"
#include "plant/model/robot_model.h"

namespace iac {

/// The robots of scenarios, each loaded from its URDF file once: the scenario reader loads
/// a scenario's robot through one, a sweep keeps one for all its runs, so a sweep run reads
/// no file at all and one `--set` run reads its URDF once. A robot is known by its resolved
/// file, end effector and base overrides (LoadScenarioRobot's inputs); a file that fails to
/// load is tried again by the next caller. Thread-safe (a sweep's runs are read on threads).
class RobotCache {
 public:
  /// The robot of `scenario` (LoadScenarioRobot), loaded at the first call for its key.
  /// Throws as LoadScenarioRobot.
  std::shared_ptr<const RobotModel> Load(const Scenario& scenario, const PathPolicy& policy);

  /// How many robots were loaded from files (for the tests).
  int loads() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const RobotModel>> robots_;
  int loads_ = 0;
};

}  // namespace iac
