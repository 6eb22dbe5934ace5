// The experiment diagram drawn as `iac dot` draws it: the paper's Fig. 1 at the top level.

#include "diagrams/experiment/experiment_diagram.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "framework/dot_export.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/framework/parsed_dot.h"

namespace iac {
namespace {

/// `iac dot NAME [--all]`'s graph.
testing::ParsedDot Drawn(const std::string& name, bool all) {
  const ExperimentDiagram experiment(testing::ShippedScenario(name));
  DotOptions options;
  if (!all) options.hidden.insert("instrumentation");
  options.edge_labels = ExperimentDiagram::SignalSymbols();
  options.compact_labels = true;
  return testing::ParseDot(ToDot(experiment.diagram(), options));
}

std::set<std::string> EdgeLabels(const testing::ParsedDot& dot) {
  std::set<std::string> labels;
  for (const auto& [key, attributes] : dot.edges) labels.insert(attributes.at("label"));
  return labels;
}

TEST(ExperimentDiagram, Fig4DrawsThePapersFigure1) {
  const testing::ParsedDot dot = Drawn("fig4", false);
  // Fig. 1's boxes: the trajectory, the controller (PD law, computed torque, estimator,
  // inverse estimate) as a cluster, the plant; no instrumentation.
  EXPECT_EQ(dot.clusters, std::set<std::string>{"controller"});
  const std::set<std::string> expected{"trajectory",           "plant",
                                       "controller/pd",        "controller/law",
                                       "controller/estimator", "controller/inverse",
                                       "controller/hold"};
  EXPECT_EQ(dot.node_ids(), expected);
  for (const char* inside :
       {"controller/pd", "controller/law", "controller/estimator", "controller/inverse"}) {
    EXPECT_EQ(dot.cluster_of.at(inside), "controller") << inside;
  }
  // Its signals, by the paper's symbols.
  const std::set<std::string> labels = EdgeLabels(dot);
  for (const char* symbol : {"X_d", "Xd_d", "Xdd_d", "X", "Xd", "Xdd_c", "u", "q", "qd", "qdd",
                             "xdd_s", "xbar", "H", "V"}) {
    EXPECT_EQ(labels.count(symbol), 1u) << symbol;
  }
  EXPECT_EQ(dot.edges.count("controller/pd:o0 -> controller/law:i0"), 1u);
  EXPECT_EQ(dot.edges.count("controller/estimator:o0 -> controller/inverse:i0"), 1u);
  EXPECT_EQ(dot.edges.count("controller/hold:o0 -> plant:i0"), 1u);
}

TEST(ExperimentDiagram, TheLoggerAppearsOnlyWhenAskedFor) {
  auto has_logger = [](const testing::ParsedDot& dot) {
    for (const std::string& id : dot.node_ids()) {
      if (id == "instrumentation/log") return true;
    }
    return false;
  };
  EXPECT_FALSE(has_logger(Drawn("fig4", false)));
  const testing::ParsedDot all = Drawn("fig4", true);
  EXPECT_TRUE(has_logger(all));
  EXPECT_EQ(all.clusters.count("instrumentation"), 1u);
}

TEST(ExperimentDiagram, Fig4ExtDrawsTheExtendedLawWithoutTheXddsLoop) {
  const testing::ParsedDot dot = Drawn("fig4-ext", false);
  EXPECT_EQ(dot.node_ids().count("controller/inverse"), 0u);  // [A | d] is used directly
  const std::set<std::string> labels = EdgeLabels(dot);
  EXPECT_EQ(labels.count("xdd_s"), 0u);
  EXPECT_EQ(labels.count("Xdd"), 1u);  // the direct form measures the task acceleration
}

TEST(ExperimentDiagram, AScenarioNameWithDotsNamesTheDiagramWithUnderscores) {
  // '.' is allowed in a scenario's name (a file name) but separates ports in a block path;
  // the fuzzer's tests/corpus/scenario/crash-6ba98c81... was such a name.
  Scenario scenario = testing::ShippedScenario("fig8");
  scenario.name = "fig8.run.2";
  const ExperimentDiagram experiment(scenario);
  EXPECT_EQ(experiment.diagram().name(), "fig8_run_2");
  EXPECT_EQ(experiment.scenario().name, "fig8.run.2");
}

}  // namespace
}  // namespace iac
