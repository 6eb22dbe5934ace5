#pragma once

#include <memory>
#include <string>

#include "framework/leaf_block.h"

namespace iac {

/// From the estimate xbar = [m_1; b_1; ...; m_n; b_n] (eqs. 8-9, 19) to the Hbar and Vbar
/// the computed-torque laws need: Mbar is symmetrized, (Mbar + Mbar^T) / 2 = Q diag(l) Q^T,
/// its eigenvalues are floored at alpha > 0 (the bound Mbar >= alpha I that Sec. IV
/// assumes), and
///   Hbar = Mbar^-1 = Q diag(1 / max(l, alpha)) Q^T,   Vbar = -Hbar bbar   (eq. 9).
///
/// Input:  "xbar" (n (n+1)).
/// Outputs: "H" (n*n, row-major), "V" (n), "M" (n*n, the symmetrized, floored Mbar),
///          "b" (n, = bbar), "floored" (1: 1 when some eigenvalue was raised to alpha, else 0).
/// Parameter: "alpha" (1, in the units of M, e.g. 1/(kg m^2)); default 1e-6.
class InverseEstimate : public LeafBlock {
 public:
  InverseEstimate(std::string name, int num_joints, double alpha = 1e-6);

  int num_joints() const { return n_; }

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Scratch& Update(const BlockContext& context) const;

  int n_;
  int alpha_;
};

}  // namespace iac
