#pragma once

namespace iac {

/// How InverseEstimate treats the skew part of Mbar (blocks/README.md says why it is kept).
enum class InverseSymmetry { kKeepSkew, kSymmetrize };

/// What a user chooses of an InverseEstimate (a scenario's `adaptation.alpha` and
/// `adaptation.inverse_symmetry`), with its defaults written here once.
struct InverseEstimateSettings {
  /// Default of parameter "alpha": the floor of Mbar's eigenvalues (units of M, e.g.
  /// 1/(kg m^2)), > 0.
  double alpha = 1e-6;
  InverseSymmetry inverse_symmetry = InverseSymmetry::kKeepSkew;
};

}  // namespace iac
