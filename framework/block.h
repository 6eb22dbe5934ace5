#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "framework/port.h"

namespace iac {

class Context;
class Diagram;

/// The structure shared by every block of a diagram: a name and named ports of fixed size
/// (vectors, or matrices of fixed shape). A Block holds no values (time, state, parameters and port
/// values live in a Context), so one block can be simulated in many contexts. Leaf blocks derive
/// from LeafBlock; a Diagram is itself a Block, so diagrams nest.
class Block {
 public:
  virtual ~Block();
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  const std::string& name() const { return name_; }
  /// Path from the root diagram, e.g. "controller/estimator" (the root's own name is
  /// left out of its descendants' paths).
  std::string path() const;
  /// The diagram that owns this block, or nullptr for a root.
  const Diagram* parent() const { return parent_; }

  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  const InputPort& input(int index) const;
  const OutputPort& output(int index) const;
  /// Ports by name; throws std::invalid_argument naming the block and its ports if absent.
  const InputPort& input(std::string_view name) const;
  const OutputPort& output(std::string_view name) const;

  /// True when output `output` depends on input `input` at the same instant.
  virtual bool HasDirectFeedthrough(int input, int output) const = 0;

  /// A context with this block as its root: default state and parameters, time 0, every
  /// input of this block left to be fixed with Context::FixInput.
  std::unique_ptr<Context> CreateDefaultContext() const;

 protected:
  /// `name` must be non-empty and contain neither '/' nor '.' (they separate paths).
  explicit Block(std::string name);
  /// Ports of rows x cols elements (cols = 1 for a vector).
  const InputPort& AddInput(std::string name, int rows, int cols);
  const OutputPort& AddOutput(std::string name, int rows, int cols);

 private:
  friend class DiagramBuilder;
  std::string name_;
  const Diagram* parent_ = nullptr;
  std::vector<std::unique_ptr<InputPort>> inputs_;
  std::vector<std::unique_ptr<OutputPort>> outputs_;
};

}  // namespace iac
