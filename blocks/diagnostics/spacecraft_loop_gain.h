#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// Spectral radius of the gain of the sampled spacecraft-acceleration loop of eq. (51),
///   G = J_m^# J_s H_ss^-1 H_sm   (J_m^# the inverse, or the pseudo-inverse for n != k),
/// from the true robot's H and task Jacobian J = [J_s, J_m] at the measured state (the
/// plant's "H" and "J" outputs: no model of its own). With exact Hbar, eq. (51) fed with the
/// previous sample's vd_s iterates qdd_k = G qdd_(k-1) + const, which diverges when
/// rho(G) >= 1 however fast it samples. A diagnostic; 0 for a fixed base (no loop).
///
/// Inputs: "H" (nv x nv), "J" (k x nv), nv = nb + n. Output: "rho" (1), dimensionless.
class SpacecraftLoopGain : public LeafBlock {
 public:
  /// For a robot with `num_base_v` base and `num_joints` joint velocity coordinates and a
  /// task of `task_dimension` rows.
  SpacecraftLoopGain(std::string name, int num_base_v, int num_joints, int task_dimension);

  /// rho(G) from H and J as above (on the stack up to 16 velocity coordinates).
  static double SpectralRadius(const Eigen::Ref<const Eigen::MatrixXd>& H,
                               const Eigen::Ref<const Eigen::MatrixXd>& J, int num_base_v);
};

}  // namespace iac
