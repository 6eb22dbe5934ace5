#include "framework/data_folder.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace iac {

namespace fs = std::filesystem;

std::string DataFolder(const char* variable, const std::string& name, const std::string& marker,
                       const std::string& source_folder) {
  if (const char* env = std::getenv(variable); env != nullptr && *env != '\0') return env;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "iac" / name;
    if (marker.empty() ? fs::is_directory(installed, error)
                       : fs::exists(installed / marker, error)) {
      return installed.string();
    }
  }
  return source_folder;
}

}  // namespace iac
