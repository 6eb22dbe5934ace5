#pragma once

#include <memory>
#include <optional>
#include <string>

#include "framework/leaf_block.h"
#include "plant/free_floating_model.h"
#include "plant/robot_parameters.h"

namespace iac {

/// Spectral radius of the gain of the sampled spacecraft-acceleration loop of eq. (51),
///   G = J_m^-1 J_s H_ss^-1 H_sm,
/// for the true robot at the measured state. With exact Hbar, eq. (51) fed with the
/// previous sample's xdd_s iterates qdd_k = G qdd_(k-1) + const, which diverges when
/// rho(G) >= 1 however fast it samples. A diagnostic: the true robot carries its payload
/// until `release_time` (if any) and none after.
///
/// Inputs: "q", "v" (3+n). Output: "rho" (1), dimensionless.
class SpacecraftLoopGain : public LeafBlock {
 public:
  SpacecraftLoopGain(std::string name, const RobotParameters& truth,
                     std::optional<double> release_time = std::nullopt);
  ~SpacecraftLoopGain() override;

  /// rho(G) of `model` at (q, v); J_m^-1 is the pseudo-inverse when n != 2. Allocates.
  static double SpectralRadius(const FreeFloatingModel& model, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v);

 private:
  FreeFloatingModel loaded_;
  std::optional<FreeFloatingModel> released_;
  std::optional<double> release_time_;
};

}  // namespace iac
