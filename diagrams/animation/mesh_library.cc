#include "diagrams/animation/mesh_library.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "diagrams/scenario/scenario_setup.h"

namespace iac {

namespace fs = std::filesystem;

namespace {

/// "stl", "obj", "dae" from the file's extension (any case); empty for another.
std::string FormatOf(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".stl" || extension == ".obj" || extension == ".dae") {
    return extension.substr(1);
  }
  return "";
}

}  // namespace

std::string Base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned value = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      value = (value << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kDigits[(value >> (18 - 6 * k)) & 63u] : '=';
    }
  }
  return out;
}

MeshLibrary::MeshLibrary(MeshFolders folders, std::size_t budget_bytes)
    : folders_(std::move(folders)), budget_(budget_bytes) {}

std::string MeshLibrary::Resolve(const std::string& uri, const std::string& instead) {
  const std::string package = "package://";
  fs::path folder, file;
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const auto it = folders_.packages.find(name);
    if (it == folders_.packages.end()) {
      warnings_.push_back("mesh '" + uri + "': no folder for package '" + name +
                          "' (give one with --package-path " + name +
                          "=DIR or robot.packages); drawn as " + instead);
      return "";
    }
    folder = it->second;
    file = folder / (slash == std::string::npos ? "" : rest.substr(slash + 1));
  } else {
    const std::string path = uri.rfind("file://", 0) == 0 ? uri.substr(7) : uri;
    folder = folders_.urdf_folder.empty() ? "." : folders_.urdf_folder;
    file = fs::path(path).is_absolute() ? fs::path(path) : folder / path;
  }
  try {
    const fs::path resolved = ResolvedPath(file, uri);
    if (!folders_.allow_any_path && !IsInside(ResolvedPath(folder, folder.string()), resolved)) {
      warnings_.push_back("mesh '" + uri + "' is outside its folder '" + folder.string() +
                          "' (pass --allow-any-path to allow it); drawn as " + instead);
      return "";
    }
    return resolved.string();
  } catch (const std::invalid_argument& e) {
    warnings_.push_back("mesh '" + uri + "': " + e.what() + "; drawn as " + instead);
    return "";
  }
}

std::optional<MeshData> MeshLibrary::Read(const std::string& uri, const std::string& instead) {
  if (const auto it = read_.find(uri); it != read_.end()) return it->second;
  std::optional<MeshData>& entry = read_[uri];
  const std::string format = FormatOf(uri);
  if (format.empty()) {
    warnings_.push_back("mesh '" + uri +
                        "': expected an STL, OBJ or Collada (.dae) file; drawn as " + instead);
    return entry;
  }
  const std::string path = Resolve(uri, instead);
  if (path.empty()) return entry;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in || bytes.str().empty()) {
    warnings_.push_back("mesh '" + uri + "': cannot read '" + path + "'; drawn as " + instead);
    return entry;
  }
  std::string base64 = Base64(bytes.str());
  if (used_ + base64.size() > budget_) {
    warnings_.push_back("mesh '" + uri + "': its " + std::to_string(base64.size()) +
                        " bytes (base64) would pass the page's budget of " +
                        std::to_string(budget_) + " bytes of meshes; drawn as " + instead);
    return entry;
  }
  used_ += base64.size();
  entry = MeshData{format, std::move(base64)};
  return entry;
}

}  // namespace iac
