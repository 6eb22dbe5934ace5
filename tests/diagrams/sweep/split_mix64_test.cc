#include "diagrams/sweep/split_mix64.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(SplitMix64Test, MatchesTheReferenceOutputs) {
  // The reference implementation's first outputs (Vigna, splitmix64.c) for seeds 0 and
  // 1234567.
  SplitMix64 zero(0);
  EXPECT_EQ(zero.Next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(zero.Next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(zero.Next(), 0x06C45D188009454Full);
  SplitMix64 other(1234567);
  EXPECT_EQ(other.Next(), 6457827717110365317ull);
  EXPECT_EQ(other.Next(), 3203168211198807973ull);
  EXPECT_EQ(other.Next(), 9817491932198370423ull);
}

TEST(SplitMix64Test, DeriveIsTheStreamsOutputAtThatIndex) {
  SplitMix64 stream(42);
  for (std::uint64_t index = 0; index < 100; ++index) {
    EXPECT_EQ(SplitMix64::Derive(42, index), stream.Next()) << "index " << index;
  }
  // Whatever order asks: run 7's seed does not depend on the runs computed before.
  EXPECT_EQ(SplitMix64::Derive(42, 7), SplitMix64::Derive(42, 7));
  EXPECT_NE(SplitMix64::Derive(42, 7), SplitMix64::Derive(43, 7));
}

TEST(SplitMix64Test, OpenUnitNumbersLieStrictlyInsideZeroAndOne) {
  SplitMix64 random(5);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = random.NextOpenUnit();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);  // 3 sigma of the mean is about 0.0027
}

}  // namespace
}  // namespace iac
