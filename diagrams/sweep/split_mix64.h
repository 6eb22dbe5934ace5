#pragma once

#include <cstdint>

namespace iac {

/// SplitMix64 (Steele, Lea and Flood 2014; the generator Java's SplittableRandom and
/// xoshiro's seeding use): a 64-bit state advanced by a fixed odd constant and mixed on
/// output. Small, fast, and the same on every machine, so a sweep's draws are reproducible
/// from its seed alone.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  /// The next 64 random bits.
  std::uint64_t Next();
  /// A uniform number in (0, 1): (k + 1/2) 2^-53 for the top 53 bits k, never 0 or 1.
  double NextOpenUnit();

  /// Output number `index + 1` of the generator seeded with `seed`, computed directly (the
  /// state after n steps is seed + n * gamma): the seed of run `index` of a sweep, the same
  /// whatever thread, rank or order computes it.
  static std::uint64_t Derive(std::uint64_t seed, std::uint64_t index);

 private:
  static std::uint64_t Mix(std::uint64_t z);

  std::uint64_t state_;
};

}  // namespace iac
