#include "diagrams/scenario/signal_groups.h"

#include <algorithm>

namespace iac {

std::vector<std::string> SignalGroupNames() {
  return {"tracking",  "torques",  "accelerations", "momentum",   "state",     "payloads",
          "loop_gain", "singular", "estimate",      "true_model", "innovation"};
}

std::vector<std::string> DefaultSignalGroups() {
  return {"tracking", "torques", "state", "payloads", "singular", "estimate"};
}

std::vector<std::string> SummarySignalGroups(const std::vector<std::string>& logged) {
  std::vector<std::string> groups{"tracking", "torques", "state", "momentum"};
  if (std::find(logged.begin(), logged.end(), "loop_gain") != logged.end()) {
    groups.push_back("loop_gain");
  }
  return groups;
}

std::vector<std::string> TaskPoseColumns(TaskKind kind) {
  if (kind == TaskKind::kPlanarPosition) return {"ee_x", "ee_y"};
  if (kind == TaskKind::kPosition) return {"ee_x", "ee_y", "ee_z"};
  return {"ee_qw", "ee_qx", "ee_qy", "ee_qz", "ee_x", "ee_y", "ee_z"};
}

std::vector<std::string> TaskVelocityColumns(TaskKind kind) {
  if (kind == TaskKind::kPlanarPosition) return {"ee_vx", "ee_vy"};
  if (kind == TaskKind::kPosition) return {"ee_vx", "ee_vy", "ee_vz"};
  return {"ee_wx", "ee_wy", "ee_wz", "ee_vx", "ee_vy", "ee_vz"};
}

std::vector<std::string> BaseColumns(BaseKind kind) {
  if (kind == BaseKind::kPlanar) return {"theta_s", "x_s", "y_s"};
  if (kind == BaseKind::kFree) return {"qw_s", "qx_s", "qy_s", "qz_s", "x_s", "y_s", "z_s"};
  return {};
}

std::vector<std::string> IndexedColumns(const std::string& prefix, int count) {
  std::vector<std::string> names;
  for (int i = 1; i <= count; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}

std::vector<std::string> PayloadPoseColumns(const std::string& payload) {
  std::vector<std::string> names;
  for (const char* c : {"_qw", "_qx", "_qy", "_qz", "_x", "_y", "_z"}) names.push_back(payload + c);
  return names;
}

std::vector<std::string> SuffixedColumns(std::vector<std::string> names,
                                         const std::string& suffix) {
  for (std::string& name : names) name += suffix;
  return names;
}

}  // namespace iac
