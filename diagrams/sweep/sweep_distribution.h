#pragma once

#include <limits>
#include <string>
#include <vector>

#include "diagrams/sweep/split_mix64.h"

namespace iac {

/// One random dispersion of a sweep: uniform, normal (optionally truncated to [min, max])
/// or log-uniform. Each draw consumes exactly one number of the generator, so a run's draws
/// depend only on its seed and the order of the draws in the file. The normal is drawn by
/// inverting its CDF (bisection on erfc, no rejection loop): truncation never loops, however
/// little probability [min, max] holds.
class SweepDistribution {
 public:
  /// Uniform on [low, high]; needs low < high (checked by the reader).
  static SweepDistribution Uniform(double low, double high);
  /// Normal with `mean` and standard deviation `sd` > 0, cut to [min, max] (either end
  /// may be infinite); needs min < max and some probability between them.
  static SweepDistribution Normal(double mean, double sd,
                                  double min = -std::numeric_limits<double>::infinity(),
                                  double max = std::numeric_limits<double>::infinity());
  /// log x uniform on [log low, log high]; needs 0 < low < high.
  static SweepDistribution LogUniform(double low, double high);

  /// A value in [lowest(), highest()], from one number of `random`.
  double Draw(SplitMix64& random) const;

  /// The ends of the values Draw can return (infinite for an untruncated normal).
  double lowest() const { return low_; }
  double highest() const { return high_; }
  /// The values a reader tries on the scenario before anything runs: the finite ends of the
  /// range, and a normal's mean (clamped to the range).
  std::vector<double> Landmarks() const;
  /// The probability that an untruncated draw lands in [min, max] (1 for uniforms); the
  /// reader rejects a truncation that leaves none.
  double truncated_mass() const;
  /// E.g. "uniform on [0, 600]", "normal(200, 50) on [0, inf]".
  std::string Text() const;

 private:
  enum class Kind { kUniform, kNormal, kLogUniform };
  SweepDistribution(Kind kind, double a, double b, double low, double high)
      : kind_(kind), a_(a), b_(b), low_(low), high_(high) {}
  double DrawNormal(double u) const;

  Kind kind_;
  double a_, b_;       // uniform: low, high; normal: mean, sd; log-uniform: log low, log high
  double low_, high_;  // the values' range
};

}  // namespace iac
