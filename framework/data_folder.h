#pragma once

#include <string>

namespace iac {

/// The folder of one kind of IAC's shipped data (robots, scenarios, plot scripts, the
/// animation player), looked up in this order:
///  1. the environment variable `variable` (e.g. IAC_ROBOT_DIR), when set and not empty;
///  2. the installed copy beside the program, <prefix>/share/iac/<name>, when it holds
///     `marker` (a file name; empty: when the folder exists);
///  3. `source_folder`, this source tree's copy (compiled in by CMake).
std::string DataFolder(const char* variable, const std::string& name, const std::string& marker,
                       const std::string& source_folder);

}  // namespace iac
