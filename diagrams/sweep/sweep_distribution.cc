#include "diagrams/sweep/sweep_distribution.h"

#include <algorithm>
#include <cmath>

#include "framework/number_text.h"

namespace iac {

namespace {

/// The standard normal CDF, accurate in the lower tail (erfc does not cancel there).
double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

/// z with Phi(z) = p on [lo, hi] by bisection: 200 halvings reach the nearest double.
double InversePhi(double p, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (Phi(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

constexpr double kTail = 38.0;  // Phi(-38) is about 3e-316: the bisection's outer bracket

}  // namespace

SweepDistribution SweepDistribution::Uniform(double low, double high) {
  return SweepDistribution(Kind::kUniform, low, high, low, high);
}

SweepDistribution SweepDistribution::Normal(double mean, double sd, double min, double max) {
  return SweepDistribution(Kind::kNormal, mean, sd, min, max);
}

SweepDistribution SweepDistribution::LogUniform(double low, double high) {
  return SweepDistribution(Kind::kLogUniform, std::log(low), std::log(high), low, high);
}

std::vector<double> SweepDistribution::Landmarks() const {
  std::vector<double> values;
  if (std::isfinite(low_)) values.push_back(low_);
  if (kind_ == Kind::kNormal) values.push_back(std::clamp(a_, low_, high_));
  if (std::isfinite(high_)) values.push_back(high_);
  return values;
}

double SweepDistribution::truncated_mass() const {
  if (kind_ != Kind::kNormal) return 1.0;
  const double lo = (low_ - a_) / b_, hi = (high_ - a_) / b_;
  // The smaller tail's side keeps the difference accurate.
  return -lo > hi ? Phi(hi) - Phi(lo) : Phi(-lo) - Phi(-hi);
}

double SweepDistribution::Draw(SplitMix64& random) const {
  const double u = random.NextOpenUnit();
  double x = 0.0;
  switch (kind_) {
    case Kind::kUniform:
      x = a_ + (b_ - a_) * u;
      break;
    case Kind::kLogUniform:
      x = std::exp(a_ + (b_ - a_) * u);
      break;
    case Kind::kNormal:
      x = DrawNormal(u);
      break;
  }
  return std::clamp(x, low_, high_);  // rounding may step just past an end
}

/// The standardized interval is mirrored to the side of the smaller tail probabilities,
/// where Phi is accurate, and the draw mirrored back.
double SweepDistribution::DrawNormal(double u) const {
  double lo = (low_ - a_) / b_, hi = (high_ - a_) / b_;
  const bool mirrored = -lo < hi;
  if (mirrored) {
    const double mirrored_lo = -hi;
    hi = -lo;
    lo = mirrored_lo;
  }
  const double p_lo = Phi(lo), p_hi = Phi(hi);
  const double z = InversePhi(p_lo + u * (p_hi - p_lo), std::max(lo, -kTail), std::min(hi, kTail));
  return a_ + b_ * (mirrored ? -z : z);
}

std::string SweepDistribution::Text() const {
  const std::string range = "[" + NumberText(low_) + ", " + NumberText(high_) + "]";
  switch (kind_) {
    case Kind::kUniform:
      return "uniform on " + range;
    case Kind::kLogUniform:
      return "log-uniform on " + range;
    case Kind::kNormal:
      break;
  }
  return "normal(" + NumberText(a_) + ", " + NumberText(b_) + ") on " + range;
}

}  // namespace iac
