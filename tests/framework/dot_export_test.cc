#include "framework/dot_export.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/gain.h"
#include "framework/primitives/integrator.h"
#include "tests/framework/fig1_diagram.h"
#include "tests/framework/parsed_dot.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using testing::Fig1Diagram;
using testing::ParsedDot;
using testing::ParseDot;
using Strings = std::set<std::string>;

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

/// The block at `path` ("controller/hold") below `root`.
const Block& At(const Diagram& root, const std::string& path) {
  const Block* block = &root;
  for (size_t begin = 0; begin <= path.size();) {
    const size_t end = std::min(path.find('/', begin), path.size());
    block = &dynamic_cast<const Diagram&>(*block).child(path.substr(begin, end - begin));
    begin = end + 1;
  }
  return *block;
}

/// An edge key of ParsedDot: "plant:o0 -> controller:i1", ports looked up by name.
std::string Edge(const Diagram& root, const std::string& from, const std::string& out,
                 const std::string& to, const std::string& in) {
  return from + ":o" + std::to_string(At(root, from).output(out).index()) + " -> " + to + ":i" +
         std::to_string(At(root, to).input(in).index());
}

DotOptions Options(int depth, Strings hidden = {}) {
  DotOptions options;
  options.depth = depth;
  options.hidden = std::move(hidden);
  return options;
}

ParsedDot Parse(const Block& root, const DotOptions& options) {
  return ParseDot(ToDot(root, options));
}

TEST(DotExportTest, NodesEdgesAndClusters) {
  const std::string dot = ToDot(*NestedDiagram());
  EXPECT_NE(dot.find("digraph G {"), std::string::npos);
  EXPECT_NE(dot.find("rankdir=LR"), std::string::npos);
  EXPECT_NE(dot.find("subgraph cluster0"), std::string::npos);
  EXPECT_NE(dot.find("label=controller"), std::string::npos) << dot;
  EXPECT_NE(dot.find("<i0> u}|plant|{<o0> y}"), std::string::npos) << dot;
  // Edges resolved through the subdiagram's ports, with names and widths.
  EXPECT_NE(dot.find("y -> u [2]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("y -> state [2]"), std::string::npos) << dot;
}

TEST(DotExportTest, DepthZeroDrawsTheTopLevelBoxesAndTheEdgesBetweenThem) {
  const auto root = Fig1Diagram();
  const ParsedDot dot = Parse(*root, Options(0));
  EXPECT_EQ(dot.node_ids(), (Strings{"trajectory", "controller", "plant", "instrumentation"}));
  EXPECT_TRUE(dot.clusters.empty());
  EXPECT_EQ(dot.edge_keys(), (Strings{
                                 Edge(*root, "trajectory", "X_d", "controller", "X_d"),
                                 Edge(*root, "controller", "u", "plant", "u"),
                                 Edge(*root, "plant", "q", "controller", "q"),
                                 Edge(*root, "plant", "qdot", "controller", "qdot"),
                                 Edge(*root, "trajectory", "X_d", "instrumentation", "X_d"),
                                 Edge(*root, "plant", "q", "instrumentation", "q"),
                                 Edge(*root, "controller", "u", "instrumentation", "u"),
                             }));
  // A closed diagram is one bold record with its exported ports.
  EXPECT_EQ(dot.nodes.at("controller").at("style"), "bold");
  EXPECT_EQ(dot.nodes.at("controller").at("label"),
            R"({{<i0> X_d|<i1> q|<i2> qdot}|controller|{<o0> u}})");
  EXPECT_EQ(dot.nodes.at("plant").count("style"), 0u);
}

TEST(DotExportTest, DepthOneOpensTheChildDiagramsAsClusters) {
  const auto root = Fig1Diagram();
  const ParsedDot dot = Parse(*root, Options(1));
  EXPECT_EQ(dot.clusters, (Strings{"controller", "instrumentation"}));
  EXPECT_EQ(dot.node_ids(), (Strings{"trajectory", "plant", "controller/measure", "controller/pd",
                                     "controller/estimator", "controller/inverse", "controller/law",
                                     "controller/hold", "instrumentation/diagnostics",
                                     "instrumentation/mux", "instrumentation/logger"}));
  for (const char* leaf : {"controller/pd", "controller/law", "controller/hold"}) {
    EXPECT_EQ(dot.cluster_of.at(leaf), "controller") << leaf;
  }
  EXPECT_EQ(dot.cluster_of.at("instrumentation/mux"), "instrumentation");
  EXPECT_EQ(dot.cluster_of.at("plant"), "");
  EXPECT_EQ(dot.nodes.at("instrumentation/diagnostics").at("style"), "bold");
  // 8 edges of the top level's connections (instrumentation's q fans out), 9 inside the
  // controller, 2 inside the instrumentation.
  EXPECT_EQ(dot.edges.size(), 19u);
  EXPECT_TRUE(dot.edge_keys().count(Edge(*root, "controller/pd", "a", "controller/law", "a")));
  EXPECT_TRUE(dot.edge_keys().count(Edge(*root, "controller/hold", "u", "plant", "u")));
}

TEST(DotExportTest, NestedExportedPortsResolveToTheDrawnPortAtEveryDepth) {
  const auto root = Fig1Diagram();
  const auto edges = [&](int depth) { return Parse(*root, Options(depth)).edge_keys(); };
  const Strings all = edges(-1), one = edges(1), zero = edges(0);
  // An input exported two levels deep: instrumentation.X_d -> diagnostics.X_d -> error.X_d.
  const std::string leaf =
      Edge(*root, "trajectory", "X_d", "instrumentation/diagnostics/error", "X_d");
  const std::string middle = Edge(*root, "trajectory", "X_d", "instrumentation/diagnostics", "X_d");
  const std::string box = Edge(*root, "trajectory", "X_d", "instrumentation", "X_d");
  EXPECT_TRUE(all.count(leaf) && !all.count(middle) && !all.count(box));
  EXPECT_TRUE(!one.count(leaf) && one.count(middle) && !one.count(box));
  EXPECT_TRUE(!zero.count(leaf) && !zero.count(middle) && zero.count(box));
  // A fanned-out input reaches both leaves; a nested exported output leaves its leaf.
  EXPECT_TRUE(all.count(Edge(*root, "plant", "q", "instrumentation/diagnostics/error", "q")));
  EXPECT_TRUE(all.count(Edge(*root, "plant", "q", "instrumentation/mux", "q")));
  EXPECT_TRUE(
      all.count(Edge(*root, "instrumentation/diagnostics/error", "e", "instrumentation/mux", "e")));
  EXPECT_TRUE(
      one.count(Edge(*root, "instrumentation/diagnostics", "e", "instrumentation/mux", "e")));
  // The controller's exported output u: its leaf at full depth, the box's port at depth 0.
  EXPECT_TRUE(all.count(Edge(*root, "controller/hold", "u", "plant", "u")));
  EXPECT_TRUE(zero.count(Edge(*root, "controller", "u", "plant", "u")));
  EXPECT_EQ(Parse(*root, Options(-1)).cluster_of.at("instrumentation/diagnostics"),
            "instrumentation");
}

TEST(DotExportTest, HidingLeavesOutTheBlockAndEveryEdgeToOrFromIt) {
  const auto root = Fig1Diagram();
  const auto mentions = [](const std::string& s) {
    return s.find("instrumentation") != std::string::npos;
  };
  for (int depth : {-1, 0, 1}) {
    const ParsedDot full = Parse(*root, Options(depth));
    const ParsedDot hidden = Parse(*root, Options(depth, {"instrumentation"}));
    Strings nodes, edges;
    for (const std::string& n : full.node_ids()) {
      if (!mentions(n)) nodes.insert(n);
    }
    for (const std::string& e : full.edge_keys()) {
      if (!mentions(e)) edges.insert(e);
    }
    EXPECT_EQ(hidden.node_ids(), nodes) << depth;
    EXPECT_EQ(hidden.edge_keys(), edges) << depth;
    EXPECT_LT(edges.size(), full.edges.size()) << depth;
    EXPECT_FALSE(hidden.clusters.count("instrumentation")) << depth;
  }
  // A hidden leaf inside a cluster takes its edges in and out along.
  const ParsedDot dot = Parse(*root, Options(-1, {"controller/estimator"}));
  EXPECT_FALSE(dot.nodes.count("controller/estimator"));
  for (const std::string& e : dot.edge_keys())
    EXPECT_EQ(e.find("estimator"), std::string::npos) << e;
  EXPECT_TRUE(dot.edge_keys().count(Edge(*root, "controller/inverse", "H", "controller/law", "H")));
  // A root output fed by a hidden block: no terminal node, no edge.
  const ParsedDot loop = Parse(*NestedDiagram(), Options(-1, {"plant"}));
  EXPECT_EQ(loop.node_ids(), Strings{"controller/k"});
  EXPECT_TRUE(loop.edges.empty());
}

/// The record ports ("plant:o3") that a node's label draws, from its "<o3> name" fields.
Strings DrawnPorts(const ParsedDot& dot) {
  static const std::regex field(R"(<([io]\d+)>)");
  Strings ports;
  for (const auto& [id, attributes] : dot.nodes) {
    const std::string& label = attributes.at("label");
    for (std::sregex_iterator it(label.begin(), label.end(), field), end; it != end; ++it) {
      ports.insert(id + ":" + (*it)[1].str());
    }
  }
  return ports;
}

/// The record ports that the edges of `dot` leave or enter.
Strings EdgePorts(const ParsedDot& dot) {
  static const std::regex end(R"(([^ ]+:[io]\d+))");
  Strings ports;
  for (const std::string& key : dot.edge_keys()) {
    for (std::sregex_iterator it(key.begin(), key.end(), end), stop; it != stop; ++it) {
      ports.insert((*it)[1].str());
    }
  }
  return ports;
}

TEST(DotExportTest, ConnectedPortsOnlyDrawsExactlyThePortsThatCarryAnEdge) {
  const auto root = Fig1Diagram();
  for (int depth : {-1, 0, 1}) {
    for (bool hide : {false, true}) {
      DotOptions options = Options(depth, hide ? Strings{"instrumentation"} : Strings{});
      const ParsedDot every = Parse(*root, options);
      options.connected_ports_only = true;
      const ParsedDot connected = Parse(*root, options);
      // The same nodes and edges; the labels keep the ports with an edge and only those.
      EXPECT_EQ(connected.node_ids(), every.node_ids()) << depth << hide;
      EXPECT_EQ(connected.edge_keys(), every.edge_keys()) << depth << hide;
      EXPECT_EQ(DrawnPorts(connected), EdgePorts(every)) << depth << hide;
    }
  }
  // A plant output that nothing reads (a diagnostic) is left out; the others keep their index.
  DiagramBuilder builder("loop");
  auto& plant =
      builder.Add<testing::SignalBlock>("plant", testing::SignalBlock::Ports{{"u", 2}},
                                        testing::SignalBlock::Ports{{"H", 4}, {"q", 2}, {"J", 4}});
  auto& law = builder.Add<testing::SignalBlock>("law", testing::SignalBlock::Ports{{"q", 2}},
                                                testing::SignalBlock::Ports{{"u", 2}});
  builder.Connect(plant.output("q"), law.input("q"));
  builder.Connect(law.output("u"), plant.input("u"));
  const auto loop = builder.Build();
  DotOptions options;
  EXPECT_EQ(Parse(*loop, options).nodes.at("plant").at("label"),
            "{{<i0> u}|plant|{<o0> H|<o1> q|<o2> J}}");
  options.connected_ports_only = true;
  EXPECT_EQ(Parse(*loop, options).nodes.at("plant").at("label"), "{{<i0> u}|plant|{<o1> q}}");
}

TEST(DotExportTest, EdgeLabelsComeFromTheMapThroughExportedPorts) {
  const auto root = Fig1Diagram();
  DotOptions options;
  options.edge_labels = {{"trajectory.X_d", "X_d"}, {"controller.u", "u"}, {"plant.q", "q"}};
  const auto label = [&](const std::string& edge) {
    return ParseDot(ToDot(*root, options)).edges.at(edge).at("label");
  };
  options.depth = 0;
  EXPECT_EQ(label(Edge(*root, "controller", "u", "plant", "u")), "u [2]");
  EXPECT_EQ(label(Edge(*root, "plant", "q", "controller", "q")), "q [5]");
  EXPECT_EQ(label(Edge(*root, "plant", "qdot", "controller", "qdot")), "qdot -> qdot [5]");
  options.depth = -1;
  // hold.u is exported as controller.u: the edge leaving it takes "u", inside and out.
  EXPECT_EQ(label(Edge(*root, "controller/hold", "u", "plant", "u")), "u [2]");
  EXPECT_EQ(label(Edge(*root, "controller/hold", "u", "controller/estimator", "u")), "u [2]");
  EXPECT_EQ(label(Edge(*root, "controller/pd", "a", "controller/law", "a")), "a -> a [2]");
  options.compact_labels = true;
  EXPECT_EQ(label(Edge(*root, "controller/hold", "u", "plant", "u")), "u");
  EXPECT_EQ(label(Edge(*root, "controller/measure", "x", "controller/pd", "x")), "x");
  // A leaf's own entry wins over its diagram's; a closed diagram finds its leaf's entry.
  options.edge_labels["controller/hold.u"] = "u_k";
  EXPECT_EQ(label(Edge(*root, "controller/hold", "u", "plant", "u")), "u_k");
  options.edge_labels.erase("controller.u");
  options.depth = 0;
  EXPECT_EQ(label(Edge(*root, "controller", "u", "plant", "u")), "u_k");
}

TEST(DotExportTest, FeedbackEdgesAreWrittenReversedSoTheForwardPathSetsTheOrder) {
  const auto root = Fig1Diagram();
  const auto feedback = [&](int depth) {
    Strings keys;
    for (const auto& [key, a] : Parse(*root, Options(depth)).edges) {
      if (a.count("dir") && a.at("dir") == "back") keys.insert(key);
    }
    return keys;
  };
  EXPECT_EQ(feedback(0), (Strings{Edge(*root, "plant", "q", "controller", "q"),
                                  Edge(*root, "plant", "qdot", "controller", "qdot")}));
  // Inside the controller the loop hold -> estimator -> inverse -> law -> hold is closed by
  // hold -> estimator (the estimator was added before the hold).
  EXPECT_EQ(feedback(-1),
            (Strings{Edge(*root, "plant", "q", "controller/measure", "q"),
                     Edge(*root, "plant", "qdot", "controller/measure", "qdot"),
                     Edge(*root, "controller/hold", "u", "controller/estimator", "u")}));
  // Written input first: "controller":i1 -> "plant":o0 with dir=back.
  const std::string dot = ToDot(*root, Options(0));
  EXPECT_NE(dot.find("dir=back, headport=\"o0:e\", label=\"q -> q [5]\", tailport=\"i1:w\""),
            std::string::npos)
      << dot;
  EXPECT_EQ(dot.find("constraint"), std::string::npos);
}

TEST(DotExportTest, TopLevelBlocksWithoutInputsGoOnTheFirstRank) {
  const std::string dot = ToDot(*Fig1Diagram(), Options(1));
  const size_t sources = dot.find("subgraph sources {\ngraph [\nrank=source];\n");
  ASSERT_NE(sources, std::string::npos) << dot;
  const std::string body = dot.substr(sources, dot.find('}', sources) - sources);
  EXPECT_NE(body.find("id=trajectory"), std::string::npos) << body;
  EXPECT_EQ(body.find("id=plant"), std::string::npos) << body;
  // Inputless blocks inside a cluster stay in it.
  EXPECT_EQ(ToDot(*NestedDiagram()).find("sources"), std::string::npos);
}

TEST(DotExportTest, BlockLabelsReplaceCaptions) {
  const auto root = Fig1Diagram();
  DotOptions options = Options(1);
  options.block_labels = {{"controller/pd", "PD law"}, {"controller", "IAC"}};
  const std::string text = ToDot(*root, options);
  EXPECT_EQ(ParseDot(text).nodes.at("controller/pd").at("label"),
            R"({{<i0> X_d|<i1> x}|PD\ law|{<o0> a}})");
  EXPECT_NE(text.find("label=IAC"), std::string::npos);
}

/// Runs `dot -Tsvg` on `text`; returns its stderr (warnings: an unknown record port, ...)
/// and checks it made an SVG.
std::string RenderSvg(const std::string& text, const std::string& name) {
  static const testing::ScratchDir dir("dot_export");
  const std::string path = (dir.path() / name).string();
  std::ofstream(path + ".dot") << text;
  const int rc =
      std::system(("dot -Tsvg " + path + ".dot -o " + path + ".svg 2> " + path + ".err").c_str());
  EXPECT_EQ(rc, 0) << name;
  std::ifstream svg(path + ".svg"), err(path + ".err");
  const std::string image((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(image.find("<svg"), std::string::npos) << name;
  return std::string((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
}

TEST(DotExportTest, GraphvizAcceptsEveryVariantWithoutWarnings) {
  if (std::system("command -v dot > /dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
  EXPECT_EQ(RenderSvg(ToDot(*NestedDiagram()), "loop"), "");
  const auto root = Fig1Diagram();
  EXPECT_EQ(RenderSvg(ToDot(At(*root, "plant")), "leaf"), "");
  for (int depth : {-1, 0, 1}) {
    for (bool hide : {false, true}) {
      for (bool compact : {false, true}) {
        DotOptions options = Options(depth, hide ? Strings{"instrumentation"} : Strings{});
        options.edge_labels = {{"plant.q", "q"}, {"controller.u", "u"}};
        options.block_labels = {{"controller/pd", "PD operational law"}};
        options.compact_labels = compact;
        const std::string name =
            std::to_string(depth) + (hide ? "_hidden" : "") + (compact ? "_compact" : "");
        EXPECT_EQ(RenderSvg(ToDot(*root, options), name), "") << name;
      }
    }
  }
}

}  // namespace
}  // namespace iac
