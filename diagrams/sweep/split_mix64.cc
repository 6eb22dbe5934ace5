#include "diagrams/sweep/split_mix64.h"

namespace iac {

namespace {
constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ull;  // 2^64 / golden ratio, odd
}  // namespace

std::uint64_t SplitMix64::Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::Next() {
  state_ += kGamma;
  return Mix(state_);
}

double SplitMix64::NextOpenUnit() {
  const std::uint64_t top = Next() >> 11;  // 53 bits
  return (static_cast<double>(top) + 0.5) * 0x1.0p-53;
}

std::uint64_t SplitMix64::Derive(std::uint64_t seed, std::uint64_t index) {
  return Mix(seed + (index + 1) * kGamma);  // unsigned: wraps modulo 2^64 as Next() does
}

}  // namespace iac
