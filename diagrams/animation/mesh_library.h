#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace iac {

/// Where a robot's mesh files may be read from: `package://NAME/...` in the folder of
/// package NAME, a relative path in the URDF's folder. A path that leaves its folder (`..`,
/// a link, an absolute or `file://` path) is refused unless `allow_any_path` (the CLI's
/// --allow-any-path), so that a URDF or a scenario cannot make `iac` read files elsewhere.
struct MeshFolders {
  std::map<std::string, std::string> packages;  ///< package name -> its folder
  std::string urdf_folder;                      ///< the URDF file's folder
  bool allow_any_path = false;
};

/// A mesh file's contents for an animation page: its format by extension ("stl", "obj",
/// "dae") and its bytes in base64 (RFC 4648).
struct MeshData {
  std::string format;
  std::string base64;
};

/// Reads the mesh files of a robot's visuals for an animation (AnimationBodies), each once,
/// within a budget of inlined bytes (10 MB of base64 by default: a page stays small enough
/// to open; Universal Robots' UR5 takes 8.9 MB), and keeps a warning for each mesh it cannot give:
/// not found, outside its folder, an unknown package or format, over the budget. Such a mesh is
/// drawn as its link's collision geometry if the link has one, else as a link without
/// visuals (a capsule).
class MeshLibrary {
 public:
  static constexpr std::size_t kDefaultBudget = 10000000;  // bytes of base64

  explicit MeshLibrary(MeshFolders folders, std::size_t budget_bytes = kDefaultBudget);

  /// The mesh of a URDF `<mesh filename>`, or none and a warning naming it, which says what
  /// is drawn `instead`.
  std::optional<MeshData> Read(const std::string& uri, const std::string& instead = "a capsule");

  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  /// The file `uri` names, resolved and checked against its folder; empty with a warning.
  std::string Resolve(const std::string& uri, const std::string& instead);

  MeshFolders folders_;
  std::size_t budget_;
  std::size_t used_ = 0;
  std::map<std::string, std::optional<MeshData>> read_;  // by uri
  std::vector<std::string> warnings_;
};

/// `bytes` in base64 (RFC 4648, with padding).
std::string Base64(const std::string& bytes);

}  // namespace iac
