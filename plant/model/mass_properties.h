#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace iac {

/// Mass, centre of mass and central inertia of one rigid body, all in one frame B (the body
/// frame unless said otherwise). Plain data: Problem() says whether it is physical.
struct MassProperties {
  double mass = 0.0;                                         ///< kg
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< m, p_BC: centre C in B
  /// kg m^2, about the centre of mass C, in B's axes (symmetric; ixy = inertia(0, 1), as URDF).
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();

  /// The same body in frame A, given B's pose in A (X_AB): p_AC = X_AB p_BC and
  /// I_A = R_AB I R_AB^T (made exactly symmetric).
  MassProperties Transformed(const Eigen::Isometry3d& X_AB) const;

  /// The rigid union of this body and `other` (both in the same frame): masses add, the
  /// centre of mass is the mass-weighted mean and the inertia about it follows the
  /// parallel-axis theorem, I = sum_k [I_k + m_k (|d_k|^2 1 - d_k d_k^T)], d_k = c_k - c.
  /// A massless operand (IsMassless()) leaves the other exactly unchanged.
  MassProperties Combined(const MassProperties& other) const;

  /// True for a massless frame: mass 0 and a zero inertia.
  bool IsMassless() const { return mass == 0.0 && inertia.isZero(0.0); }

  /// "" if `mass` is finite and > 0, else "must be > 0, got -3".
  static std::string MassProblem(double mass);
  /// "" if `inertia` is finite, symmetric, positive definite and its principal moments
  /// satisfy the triangle inequality (I1 + I2 >= I3 for every order, to a relative 1e-12,
  /// so that a flat plate (I/2, I/2, I) passes); else what is wrong, with its numbers.
  static std::string InertiaProblem(const Eigen::Matrix3d& inertia);
  /// "" if physical, else the first problem prefixed by its field: "mass must be > 0, got 0",
  /// "center_of_mass must be finite, got (nan, 0, 0)", "inertia must be ...".
  std::string Problem() const;
};

}  // namespace iac
