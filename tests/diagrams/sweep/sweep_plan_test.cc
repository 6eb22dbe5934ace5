#include "diagrams/sweep/sweep_plan.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagrams/sweep/split_mix64.h"
#include "diagrams/sweep/sweep_reader.h"

namespace iac {
namespace {

SweepPlan PlanOf(const std::string& text) { return SweepReader::ReadText(text, "test.yaml", "."); }

const char* const kTwoKeyGrid =
    "base: fig4\ngrid:\n  controller.law: [paper, extended]\n"
    "  payloads[0].mass: [0, 100, 200]\n";

TEST(SweepPlanTest, ATwoKeyGridIsTheCartesianProductLastKeyFastest) {
  const SweepPlan plan = PlanOf(kTwoKeyGrid);
  ASSERT_EQ(plan.size(), 6);
  const std::vector<std::vector<std::string>> expected{{"paper", "0"},      {"paper", "100"},
                                                       {"paper", "200"},    {"extended", "0"},
                                                       {"extended", "100"}, {"extended", "200"}};
  for (int i = 0; i < plan.size(); ++i) {
    const SweepPoint point = plan.Point(i);
    EXPECT_EQ(point.index, i);
    EXPECT_EQ(point.labels, expected[static_cast<std::size_t>(i)]) << "run " << i;
    const Scenario scenario = plan.ScenarioOf(point);
    EXPECT_EQ(scenario.controller.law, i < 3 ? ControlLaw::kPaper : ControlLaw::kExtended);
    EXPECT_EQ(scenario.payloads[0].mass, 100.0 * (i % 3));
    EXPECT_EQ(scenario.name, "fig4");
  }
}

TEST(SweepPlanTest, EachRunsSeedIsDerivedFromTheSweepSeedAndItsIndexAlone) {
  const SweepPlan plan = PlanOf("base: fig4\nrandom: {samples: 5, seed: 99}\n");
  const SweepPoint late = plan.Point(4);  // asked first: nothing depends on order
  for (int i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(plan.Point(i).seed, SplitMix64::Derive(99, static_cast<std::uint64_t>(i)));
  }
  EXPECT_EQ(late.seed, plan.Point(4).seed);
  EXPECT_NE(plan.Point(0).seed, plan.Point(1).seed);
  EXPECT_NE(plan.Point(0).seed,
            PlanOf("base: fig4\nrandom: {samples: 5, seed: 98}\n").Point(0).seed);
}

const char* const kRandom =
    "base: fig4\nrandom:\n  samples: 50\n  seed: 7\n  draws:\n"
    "    payloads[0].mass: {uniform: [100, 600]}\n"
    "    adaptation.k0: {normal: {mean: 50, sd: 20, min: 10, max: 90}}\n";

TEST(SweepPlanTest, RandomDrawsAreInBoundsAndReproducible) {
  const SweepPlan plan = PlanOf(kRandom), again = PlanOf(kRandom);
  for (int i = 0; i < plan.size(); ++i) {
    const SweepPoint point = plan.Point(i);
    const double mass = std::stod(point.labels[0]), k0 = std::stod(point.labels[1]);
    EXPECT_GE(mass, 100.0);
    EXPECT_LE(mass, 600.0);
    EXPECT_GE(k0, 10.0);
    EXPECT_LE(k0, 90.0);
    EXPECT_EQ(point.labels, again.Point(i).labels);
    // The draws are those of the run's own generator, in file order.
    SplitMix64 random(point.seed);
    EXPECT_EQ(mass, plan.spec().draws[0].distribution.Draw(random));
    EXPECT_EQ(k0, plan.spec().draws[1].distribution.Draw(random));
    // ... and the scenario gets exactly the value the table shows.
    EXPECT_EQ(plan.ScenarioOf(point).payloads[0].mass, mass);
  }
  EXPECT_NE(plan.Point(0).labels, plan.Point(1).labels);
}

TEST(SweepPlanTest, AGridWithRandomDrawsRunsEverySampleAtEveryGridPoint) {
  const SweepPlan plan = PlanOf(
      "base: fig4\ngrid: {controller.law: [paper, extended]}\n"
      "random: {samples: 3, draws: {'payloads[0].mass': {uniform: [0, 600]}}}\n");
  ASSERT_EQ(plan.size(), 6);
  EXPECT_EQ(plan.keys(), (std::vector<std::string>{"controller.law", "payloads[0].mass"}));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(plan.Point(i).labels[0], i < 3 ? "paper" : "extended");
  EXPECT_NE(plan.Point(0).labels[1], plan.Point(3).labels[1]);  // one seed per run
}

TEST(SweepPlanTest, TheFingerprintChangesWithWhatDecidesTheRuns) {
  const std::uint64_t print = PlanOf(kTwoKeyGrid).fingerprint();
  EXPECT_EQ(PlanOf(kTwoKeyGrid).fingerprint(), print);
  EXPECT_EQ(PlanOf(std::string(kTwoKeyGrid) + "retention: all\n").fingerprint(), print);
  EXPECT_NE(PlanOf(std::string(kTwoKeyGrid) + "set: {duration: 2}\n").fingerprint(), print);
  EXPECT_NE(PlanOf("base: fig4\ngrid:\n  controller.law: [paper, extended]\n"
                   "  payloads[0].mass: [0, 100, 201]\n")
                .fingerprint(),
            print);
}

}  // namespace
}  // namespace iac
