#pragma once

#include <string>
#include <vector>

namespace iac {

/// The robots shipped with IAC (robots/*.urdf): "paper", "planar3", "ets7".
std::vector<std::string> ShippedRobotNames();

/// The URDF file of `name_or_path`: a path (it contains '/' or ends in ".urdf") as given;
/// a shipped robot's name as robots/<name>.urdf, looked up in $IAC_ROBOT_DIR, else in the
/// installed copy next to the program (<prefix>/share/iac/robots), else in this source
/// tree. Throws RobotModelError naming the shipped robots if the name is none of them.
std::string RobotFile(const std::string& name_or_path);

}  // namespace iac
