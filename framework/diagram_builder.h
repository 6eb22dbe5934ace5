#pragma once

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "framework/context.h"
#include "framework/diagram.h"

namespace iac {

/// Assembles a Diagram: add blocks, connect output -> input, export ports, fix inputs to
/// constants, then Build() once. Errors name the ports with their block paths:
///  - Add: a block name that is empty or already taken;
///  - Connect: ports of blocks not in this builder, size mismatch (both sizes given), a
///    matrix input fed by a port of another shape (a vector input accepts a matrix of its
///    size, in the matrix's column-major storage), an input connected twice;
///  - Build: an input neither connected, exported nor fixed; an algebraic loop, printed as
///    the whole cycle port by port ("algebraic loop: a.y -> b.u -> b.y -> a.u -> a.y").
/// The evaluation order is a topological sort (Boost.Graph) over port-level edges:
/// connections, plus input -> output edges inside each block with direct feedthrough.
class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string name = "diagram");

  /// Constructs a block in place: `Add<Gain>("k", matrix)`. Returns the block.
  template <class B, class... Args>
  B& Add(Args&&... args) {
    static_assert(std::is_base_of_v<Block, B>, "Add<B>: B must derive from iac::Block");
    return AddBlock(std::make_unique<B>(std::forward<Args>(args)...));
  }
  /// Takes ownership of a block (e.g. a built Diagram). Returns it.
  template <class B>
  B& AddBlock(std::unique_ptr<B> block) {
    B& ref = *block;
    Adopt(std::unique_ptr<Block>(std::move(block)));
    return ref;
  }

  void Connect(const OutputPort& from, const InputPort& to);
  /// Makes `to` an input of the diagram called `name`. Exporting several child inputs
  /// under one name (of equal size) fans the diagram input out to all of them.
  /// Returns the diagram input's index.
  int ExportInput(const InputPort& to, const std::string& name);
  /// Makes `from` an output of the diagram called `name`. Returns its index.
  int ExportOutput(const OutputPort& from, const std::string& name);
  /// Feeds `to` with a constant instead of a connection.
  void FixInput(const InputPort& to, const Eigen::VectorXd& value);

  /// Checks and returns the diagram; the builder is spent afterwards.
  std::unique_ptr<Diagram> Build();

 private:
  void Adopt(std::unique_ptr<Block> block);
  void CheckOwned(const Port& port, const char* what) const;
  void CheckInputFree(const InputPort& to) const;
  void ThrowIfBuilt() const;

  std::unique_ptr<Diagram> diagram_;
  std::vector<std::string> exported_input_names_;
  std::vector<std::string> exported_output_names_;
};

}  // namespace iac
