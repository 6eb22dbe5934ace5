#include "framework/dot_export.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/gain.h"
#include "framework/primitives/integrator.h"

namespace iac {
namespace {

std::unique_ptr<Diagram> NestedDiagram() {
  DiagramBuilder inner_builder("controller");
  auto& k = inner_builder.Add<Gain>("k", Eigen::MatrixXd::Identity(2, 2));
  inner_builder.ExportInput(k.input("u"), "x");
  inner_builder.ExportOutput(k.output("y"), "u");
  DiagramBuilder builder("loop");
  auto& plant = builder.Add<Integrator>("plant", Eigen::VectorXd::Zero(2));
  auto& controller = builder.AddBlock(inner_builder.Build());
  builder.Connect(plant.output("y"), controller.input("x"));
  builder.Connect(controller.output("u"), plant.input("u"));
  builder.ExportOutput(plant.output("y"), "state");
  return builder.Build();
}

TEST(DotExportTest, NodesEdgesAndClusters) {
  const std::string dot = ToDot(*NestedDiagram());
  EXPECT_NE(dot.find("digraph G {"), std::string::npos);
  EXPECT_NE(dot.find("subgraph cluster0"), std::string::npos);
  EXPECT_NE(dot.find("label=controller"), std::string::npos) << dot;
  EXPECT_NE(dot.find("<i0> u}|plant|{<o0> y}"), std::string::npos) << dot;
  // Edges resolved through the subdiagram's ports, with names and widths.
  EXPECT_NE(dot.find("y -> u [2]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("y -> state [2]"), std::string::npos) << dot;
}

TEST(DotExportTest, GraphvizAcceptsIt) {
  if (std::system("command -v dot > /dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
  const std::string path = ::testing::TempDir() + "/iac_dot_test.dot";
  std::ofstream(path) << ToDot(*NestedDiagram());
  EXPECT_EQ(std::system(("dot -Tsvg " + path + " -o " + path + ".svg").c_str()), 0);
  std::ifstream svg(path + ".svg");
  std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace iac
