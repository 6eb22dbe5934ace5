#include "diagrams/scenario/robot_cache.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "diagrams/experiment/experiment_diagram.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "diagrams/sweep/sweep_plan.h"
#include "diagrams/sweep/sweep_reader.h"
#include "diagrams/yaml/yaml_overrides.h"
#include "plant/model/robot_model.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;

YamlOverrides Sets(const std::vector<std::string>& sets) {
  YamlOverrides overrides(ScenarioReader::Aliases());
  for (const std::string& set : sets) overrides.Add(set);
  return overrides;
}

TEST(RobotCache, AScenarioReadWithOverridesLoadsItsRobotOnce) {
  // A plain override, and one that indexes into the gains the file leaves at their default
  // (the reader then resolves the file without the overrides first): one load either way.
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"k0=100"}, {"controller.gains.kp[1]=5", "payloads[0].mass=3"}}) {
    RobotCache robots;
    const Scenario s = ScenarioReader::ReadFile(ScenarioFile("fig4"), Sets(sets), {}, &robots);
    EXPECT_EQ(robots.loads(), 1) << sets[0];
    EXPECT_EQ(s.loaded_robot.model.get(), robots.Load(s, {}).get()) << sets[0];
    EXPECT_EQ(robots.loads(), 1) << sets[0];
  }
  RobotCache robots;
  const Scenario s = ScenarioReader::ReadFile(ScenarioFile("fig4"),
                                              Sets({"controller.gains.kp[1]=5"}), {}, &robots);
  EXPECT_EQ(s.controller.kp, Eigen::Vector2d(4, 5));
}

TEST(RobotCache, ARobotIsKnownByItsFileEndEffectorAndBaseOverrides) {
  RobotCache robots;
  Scenario scenario = ScenarioReader::ReadFile(ScenarioFile("fig2"));
  const auto first = robots.Load(scenario, {});
  EXPECT_EQ(robots.Load(scenario, {}), first);
  scenario.robot.base_mass = 600.0;
  const auto heavier = robots.Load(scenario, {});
  EXPECT_NE(heavier, first);
  EXPECT_EQ(heavier->bodies()[0].mass_properties.mass, 600.0);
  scenario.robot.urdf = "ets7";
  scenario.robot.base_mass.reset();
  EXPECT_EQ(robots.Load(scenario, {})->num_joints(), 6);
  EXPECT_EQ(robots.loads(), 3);
}

TEST(RobotCache, EveryRunOfASweepSharesOneLoadOfItsRobot) {
  const SweepPlan plan = SweepReader::ReadText(
      "base: fig4-ext\nrandom:\n  samples: 12\n  draws:\n    payloads[0].mass: {uniform: [0, 600]}\n"
      "grid:\n  adaptation.form: [information, sampled]\n",
      "test.yaml", ".");
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&plan, t] {
      for (int i = t; i < plan.size(); i += 2) plan.ScenarioOf(plan.Point(i));
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(plan.size(), 24);
  EXPECT_EQ(plan.robots().loads(), 1);
}

TEST(RobotCache, TheDiagramFliesTheRobotTheReaderLoadedAndReloadsAChangedOne) {
  static const testing::ScratchDir dir("robot_cache");
  fs::copy_file(fs::path(IAC_SOURCE_DIR) / "robots" / "paper.urdf", dir.path() / "arm.urdf",
                fs::copy_options::overwrite_existing);
  std::ifstream shipped(ScenarioFile("fig2"));
  std::string text((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
  text.replace(text.find("urdf: paper"), 11, "urdf: arm.urdf");
  const fs::path file = dir.path() / "mine.yaml";
  std::ofstream(file) << text;
  Scenario scenario = ScenarioReader::ReadFile(file.string());
  fs::remove(dir.path() / "arm.urdf");  // the run must not read it again
  const ExperimentDiagram diagram(scenario);
  EXPECT_EQ(&diagram.robot(), scenario.loaded_robot.model.get());
  scenario.robot.base_mass = 700.0;  // changed in code: loaded again, and now missing
  EXPECT_THROW(ExperimentDiagram{scenario}, std::exception);
}

}  // namespace
}  // namespace iac
