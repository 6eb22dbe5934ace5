#pragma once

// Test helper: the whole text of a file.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace iac::testing {

/// The bytes of the file at `path` ("" if it cannot be read).
inline std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace iac::testing
