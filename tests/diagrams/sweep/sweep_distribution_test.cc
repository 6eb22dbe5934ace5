#include "diagrams/sweep/sweep_distribution.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace iac {
namespace {

/// `count` draws from a generator seeded with `seed`.
std::vector<double> Draws(const SweepDistribution& d, int count, std::uint64_t seed = 1) {
  SplitMix64 random(seed);
  std::vector<double> draws;
  for (int i = 0; i < count; ++i) draws.push_back(d.Draw(random));
  return draws;
}

double Mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double StandardDeviation(const std::vector<double>& x) {
  const double mean = Mean(x);
  double sum = 0.0;
  for (const double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

TEST(SweepDistributionTest, UniformDrawsStayInBoundsWithTheRightMean) {
  const std::vector<double> x = Draws(SweepDistribution::Uniform(100, 600), 20000);
  for (const double v : x) {
    ASSERT_GE(v, 100.0);
    ASSERT_LE(v, 600.0);
  }
  EXPECT_NEAR(Mean(x), 350.0, 3.0);  // sd of the mean: 1.0
  EXPECT_NEAR(StandardDeviation(x), 500 / std::sqrt(12.0), 2.0);
}

TEST(SweepDistributionTest, LogUniformIsUniformInTheLogarithm) {
  const std::vector<double> x = Draws(SweepDistribution::LogUniform(1, 1000), 20000);
  std::vector<double> logs;
  for (const double v : x) {
    ASSERT_GE(v, 1.0);
    ASSERT_LE(v, 1000.0);
    logs.push_back(std::log10(v));
  }
  EXPECT_NEAR(Mean(logs), 1.5, 0.03);  // log10 uniform on [0, 3]
}

TEST(SweepDistributionTest, NormalHasItsMeanAndStandardDeviation) {
  const std::vector<double> x = Draws(SweepDistribution::Normal(200, 50), 20000);
  EXPECT_NEAR(Mean(x), 200.0, 1.5);  // sd of the mean: 0.35
  EXPECT_NEAR(StandardDeviation(x), 50.0, 1.5);
}

TEST(SweepDistributionTest, TruncatedNormalStaysInsideEvenFarInTheTail) {
  // [0, inf): the mean of a half-normal is sd * sqrt(2 / pi).
  const std::vector<double> half = Draws(SweepDistribution::Normal(0, 1, 0), 20000);
  for (const double v : half) ASSERT_GE(v, 0.0);
  EXPECT_NEAR(Mean(half), std::sqrt(2.0 / std::acos(-1.0)), 0.02);
  // 6 to 7 sd above the mean (probability 1e-9): no rejection loop, every draw inside.
  const SweepDistribution tail = SweepDistribution::Normal(10, 2, 22, 24);
  EXPECT_GT(tail.truncated_mass(), 0.0);
  for (const double v : Draws(tail, 1000)) {
    ASSERT_GE(v, 22.0);
    ASSERT_LE(v, 24.0);
  }
  // ... and most of them near the lower end, where the density is.
  EXPECT_LT(Mean(Draws(tail, 1000)), 22.5);
}

TEST(SweepDistributionTest, DrawsAreReproducibleFromTheSeed) {
  const SweepDistribution d = SweepDistribution::Normal(0, 1, -2, 3);
  EXPECT_EQ(Draws(d, 100, 9), Draws(d, 100, 9));
  EXPECT_NE(Draws(d, 100, 9), Draws(d, 100, 10));
}

TEST(SweepDistributionTest, EachDrawUsesOneNumberOfTheGenerator) {
  SplitMix64 a(3), b(3);
  SweepDistribution::Normal(0, 1).Draw(a);
  SweepDistribution::LogUniform(1, 2).Draw(a);
  b.Next();
  b.Next();
  EXPECT_EQ(a.Next(), b.Next());
}

TEST(SweepDistributionTest, LandmarksAreTheFiniteEndsAndTheMean) {
  EXPECT_EQ(SweepDistribution::Uniform(1, 2).Landmarks(), (std::vector<double>{1, 2}));
  EXPECT_EQ(SweepDistribution::Normal(5, 1).Landmarks(), (std::vector<double>{5}));
  EXPECT_EQ(SweepDistribution::Normal(5, 1, 0).Landmarks(), (std::vector<double>{0, 5}));
  EXPECT_EQ(SweepDistribution::Normal(5, 1, 6, 7).Landmarks(), (std::vector<double>{6, 6, 7}));
  EXPECT_EQ(SweepDistribution::Normal(5, 1, 0, 9).Text(), "normal(5, 1) on [0, 9]");
}

}  // namespace
}  // namespace iac
