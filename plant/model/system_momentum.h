#pragma once

#include <Eigen/Core>

namespace iac {

/// The total momentum of a multibody system, in the world frame W.
struct SystemMomentum {
  /// kg m^2/s, about the system's centre of mass.
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  /// kg m/s.
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  /// m, the system's centre of mass.
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();
};

}  // namespace iac
