#pragma once

// A synthetic diagram shaped like the paper's Fig. 1 (operational-space IAC), built from
// dummy leaf blocks, for the DOT export tests.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/diagram_builder.h"
#include "framework/leaf_block.h"

namespace iac::testing {

/// A leaf with named ports and no behaviour: every output is zero and depends on no input
/// (so any wiring is free of algebraic loops).
class SignalBlock : public LeafBlock {
 public:
  using Ports = std::vector<std::pair<std::string, int>>;  // name, size
  SignalBlock(std::string name, const Ports& inputs, const Ports& outputs)
      : LeafBlock(std::move(name)) {
    for (const auto& [port, size] : inputs) DeclareInput(port, size);
    for (const auto& [port, size] : outputs) {
      DeclareOutput(
          port, size, [](const BlockContext&, Eigen::Ref<Eigen::VectorXd> y) { y.setZero(); },
          Feedthrough::None());
    }
  }
};

/// controller {measure, pd, estimator, inverse, law, hold}: X_d, q, qdot in, u out.
inline std::unique_ptr<Diagram> Fig1Controller() {
  DiagramBuilder b("controller");
  auto& measure = b.Add<SignalBlock>("measure", SignalBlock::Ports{{"q", 5}, {"qdot", 5}},
                                     SignalBlock::Ports{{"x", 10}});
  auto& pd = b.Add<SignalBlock>("pd", SignalBlock::Ports{{"X_d", 6}, {"x", 10}},
                                SignalBlock::Ports{{"a", 2}});
  auto& estimator = b.Add<SignalBlock>("estimator", SignalBlock::Ports{{"x", 10}, {"u", 2}},
                                       SignalBlock::Ports{{"theta", 8}});
  auto& inverse = b.Add<SignalBlock>("inverse", SignalBlock::Ports{{"theta", 8}},
                                     SignalBlock::Ports{{"H", 4}, {"V", 2}});
  auto& law = b.Add<SignalBlock>("law", SignalBlock::Ports{{"a", 2}, {"x", 10}, {"H", 4}, {"V", 2}},
                                 SignalBlock::Ports{{"tau", 2}});
  auto& hold =
      b.Add<SignalBlock>("hold", SignalBlock::Ports{{"tau", 2}}, SignalBlock::Ports{{"u", 2}});
  b.ExportInput(pd.input("X_d"), "X_d");
  b.ExportInput(measure.input("q"), "q");
  b.ExportInput(measure.input("qdot"), "qdot");
  b.ExportOutput(hold.output("u"), "u");
  b.Connect(measure.output("x"), pd.input("x"));
  b.Connect(measure.output("x"), estimator.input("x"));
  b.Connect(measure.output("x"), law.input("x"));
  b.Connect(pd.output("a"), law.input("a"));
  b.Connect(estimator.output("theta"), inverse.input("theta"));
  b.Connect(inverse.output("H"), law.input("H"));
  b.Connect(inverse.output("V"), law.input("V"));
  b.Connect(law.output("tau"), hold.input("tau"));
  b.Connect(hold.output("u"), estimator.input("u"));
  return b.Build();
}

/// instrumentation {diagnostics {error, norm}, mux, logger}: X_d, q, u in. Input q fans out
/// to diagnostics (and on to error) and to mux.
inline std::unique_ptr<Diagram> Fig1Instrumentation() {
  DiagramBuilder d("diagnostics");
  auto& error = d.Add<SignalBlock>("error", SignalBlock::Ports{{"X_d", 6}, {"q", 5}},
                                   SignalBlock::Ports{{"e", 2}});
  auto& norm =
      d.Add<SignalBlock>("norm", SignalBlock::Ports{{"e", 2}}, SignalBlock::Ports{{"n", 1}});
  d.ExportInput(error.input("X_d"), "X_d");
  d.ExportInput(error.input("q"), "q");
  d.ExportOutput(error.output("e"), "e");
  d.ExportOutput(norm.output("n"), "n");
  d.Connect(error.output("e"), norm.input("e"));
  DiagramBuilder b("instrumentation");
  auto& diagnostics = b.AddBlock(d.Build());
  auto& mux = b.Add<SignalBlock>("mux", SignalBlock::Ports{{"q", 5}, {"u", 2}, {"e", 2}},
                                 SignalBlock::Ports{{"y", 9}});
  auto& logger = b.Add<SignalBlock>("logger", SignalBlock::Ports{{"y", 9}}, SignalBlock::Ports{});
  b.ExportInput(diagnostics.input("X_d"), "X_d");
  b.ExportInput(diagnostics.input("q"), "q");
  b.ExportInput(mux.input("q"), "q");
  b.ExportInput(mux.input("u"), "u");
  b.Connect(diagnostics.output("e"), mux.input("e"));
  b.Connect(mux.output("y"), logger.input("y"));
  return b.Build();
}

/// trajectory -> controller -> plant -> back to controller; instrumentation taps X_d, q, u.
inline std::unique_ptr<Diagram> Fig1Diagram() {
  DiagramBuilder b("experiment");
  auto& trajectory =
      b.Add<SignalBlock>("trajectory", SignalBlock::Ports{}, SignalBlock::Ports{{"X_d", 6}});
  auto& controller = b.AddBlock(Fig1Controller());
  auto& plant = b.Add<SignalBlock>("plant", SignalBlock::Ports{{"u", 2}},
                                   SignalBlock::Ports{{"q", 5}, {"qdot", 5}});
  auto& instrumentation = b.AddBlock(Fig1Instrumentation());
  b.Connect(trajectory.output("X_d"), controller.input("X_d"));
  b.Connect(controller.output("u"), plant.input("u"));
  b.Connect(plant.output("q"), controller.input("q"));
  b.Connect(plant.output("qdot"), controller.input("qdot"));
  b.Connect(trajectory.output("X_d"), instrumentation.input("X_d"));
  b.Connect(plant.output("q"), instrumentation.input("q"));
  b.Connect(controller.output("u"), instrumentation.input("u"));
  return b.Build();
}

}  // namespace iac::testing
