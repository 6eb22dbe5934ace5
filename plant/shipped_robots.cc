#include "plant/shipped_robots.h"

#include <cstdlib>
#include <filesystem>

#include "plant/robot_model_error.h"

namespace iac {

namespace fs = std::filesystem;

std::vector<std::string> ShippedRobotNames() { return {"paper", "planar3", "ets7"}; }

namespace {

/// The folder of the shipped robots: $IAC_ROBOT_DIR, the installed copy, or the sources.
fs::path RobotDirectory() {
  if (const char* env = std::getenv("IAC_ROBOT_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "iac" / "robots";
    if (fs::exists(installed / "paper.urdf", error)) return installed;
  }
  return IAC_ROBOT_DIR;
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
