#include "plant/urdf/shipped_robots.h"

#include <filesystem>

#include "framework/data_folder.h"
#include "plant/model/robot_model_error.h"

namespace iac {

namespace fs = std::filesystem;

std::vector<std::string> ShippedRobotNames() { return {"paper", "planar3", "ets7", "ur5"}; }

namespace {

/// The folder of the shipped robots: $IAC_ROBOT_DIR, the installed copy, or the sources.
fs::path RobotDirectory() {
  return DataFolder("IAC_ROBOT_DIR", "robots", "paper.urdf", IAC_ROBOT_DIR);
}

}  // namespace

std::string RobotFile(const std::string& name_or_path) {
  const bool is_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".urdf") == 0);
  if (is_path) return name_or_path;
  std::string names;
  for (const std::string& name : ShippedRobotNames()) {
    if (name == name_or_path) return (RobotDirectory() / (name + ".urdf")).string();
    names += (names.empty() ? "" : ", ") + name;
  }
  throw RobotModelError("unknown robot '" + name_or_path + "'; shipped robots: " + names +
                        " (or give the path of a URDF file)");
}

}  // namespace iac
