#pragma once

#include <memory>
#include <string>

#include "blocks/estimation/inverse_estimate_settings.h"
#include "framework/leaf_block.h"

namespace iac {

/// From the estimate xbar = [m_1; b_1; ...; m_n; b_n] (eqs. 8-9, 19) to the Hbar and Vbar
/// the computed-torque laws need. Mbar is split into its symmetric part
/// S = (Mbar + Mbar^T) / 2 = Q diag(l) Q^T and skew part K = (Mbar - Mbar^T) / 2; the
/// eigenvalues of S are floored at alpha > 0 (the bound Mbar >= alpha I that Sec. IV
/// assumes: x^T Mbar x = x^T S x), giving S_f = Q diag(max(l, alpha)) Q^T, and
///   Mf = S_f + K (kKeepSkew, default)  or  Mf = S_f (kSymmetrize),
///   Hbar = Mf^-1,   Vbar = -Hbar bbar   (eq. 9).
/// Why kKeepSkew is the default: without persistent excitation Mbar need not become
/// symmetric, and the output-error convergence of Sec. IV (eqs. 24, 31, 39-40) needs the
/// law to invert the estimator's own model, u = Mbar^-1 (qdd_c - bbar). Dropping K moves
/// the closed loop's equilibrium off e = 0 (a steady tracking error; see the test). While
/// the floor is inactive, kKeepSkew gives exactly Hbar = Mbar^-1 and kSymmetrize gives
/// S^-1; with PE both tend to the symmetric H.
///
/// Input:  "xbar" ((n+1) x n: column i = [m_i; b_i], i.e. [Mbar | bbar]^T).
/// Outputs: "H" (n x n), "V" (n), "M" (n x n: Mf, symmetric in kSymmetrize),
///          "b" (n, = bbar), "floored" (1: 1 when some eigenvalue was raised to alpha, else 0).
/// Parameter: "alpha" (1, > 0, in the units of M, e.g. 1/(kg m^2)); default 1e-6.
class InverseEstimate : public LeafBlock {
 public:
  using Symmetry = InverseSymmetry;
  InverseEstimate(std::string name, int num_joints, double alpha = InverseEstimateSettings().alpha,
                  Symmetry symmetry = InverseEstimateSettings().inverse_symmetry);

  int num_joints() const { return n_; }

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Scratch& Update(const BlockContext& context) const;
  /// Mf = Q diag(max(l, alpha)) Q^T of the symmetric part S = Mf (allocates).
  void FloorEigenvalues(double alpha, Scratch* s) const;

  int n_;
  Symmetry symmetry_;
  const InputPort* xbar_;
  const Parameter* alpha_;
};

}  // namespace iac
