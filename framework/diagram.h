#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "framework/block.h"

namespace iac {

/// A block made of blocks: children wired output -> input, with some child inputs and
/// outputs exported as the diagram's own ports. Built (and checked) once by
/// DiagramBuilder; afterwards its structure is const. Its direct feedthrough is derived
/// from its children's, so a diagram nests inside another like any leaf block.
class Diagram : public Block {
 public:
  struct Connection {
    const OutputPort* from;
    const InputPort* to;
  };

  bool HasDirectFeedthrough(int input, int output) const override;

  int num_children() const { return static_cast<int>(children_.size()); }
  const Block& child(int index) const { return *children_.at(index); }
  /// The child called `name`; throws naming the diagram and its children if absent.
  const Block& child(std::string_view name) const;
  const std::vector<Connection>& connections() const { return connections_; }

  /// The output that feeds a child input, or nullptr when it is not connected inside.
  const OutputPort* source_of(const InputPort& child_input) const;
  /// Index of the diagram input that feeds a child input, or -1.
  int exported_input_of(const InputPort& child_input) const;
  /// The value a child input is fixed to by DiagramBuilder::FixInput, or nullptr.
  const Eigen::VectorXd* fixed_value_of(const InputPort& child_input) const;
  /// The child inputs fed by diagram input `index`.
  const std::vector<const InputPort*>& exported_input_targets(int index) const {
    return exported_input_targets_.at(index);
  }
  /// The child output exported as diagram output `index`.
  const OutputPort& exported_output_source(int index) const { return *exported_outputs_.at(index); }
  /// Every child output port in a dependency (topological) order, computed once at Build.
  const std::vector<const OutputPort*>& evaluation_order() const { return evaluation_order_; }

 private:
  friend class DiagramBuilder;
  explicit Diagram(std::string name) : Block(std::move(name)) {}

  std::vector<std::unique_ptr<Block>> children_;
  std::vector<Connection> connections_;
  std::unordered_map<const InputPort*, const OutputPort*> sources_;
  std::unordered_map<const InputPort*, int> exported_inputs_;
  std::unordered_map<const InputPort*, Eigen::VectorXd> fixed_inputs_;
  std::vector<std::vector<const InputPort*>> exported_input_targets_;
  std::vector<const OutputPort*> exported_outputs_;
  std::vector<const OutputPort*> evaluation_order_;
  std::vector<std::vector<bool>> feedthrough_;  // [input][output]
};

}  // namespace iac
