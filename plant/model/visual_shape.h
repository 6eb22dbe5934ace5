#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace iac {

/// One piece of a body's visual geometry (for animation only: no dynamics, no contact).
/// The shape is centred on its own frame G, placed in the body frame B at `pose` = X_BG.
struct VisualShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };

  Kind kind = Kind::kBox;
  /// By kind: box: side lengths along G's x, y, z (m); cylinder: (radius, length, 0) (m),
  /// its axis along G's z; sphere: (radius, 0, 0) (m); mesh: scale factors along x, y, z.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string mesh_file;  ///< mesh only: the file name as the URDF wrote it
  std::string link;       ///< the URDF link it belongs to (empty: none named)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_BG
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};                ///< colour and opacity, each in [0, 1]
};

}  // namespace iac
