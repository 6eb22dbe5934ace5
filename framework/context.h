#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "framework/block.h"
#include "framework/block_context.h"
#include "framework/block_scratch.h"
#include "framework/event.h"
#include "framework/simulation_result.h"

namespace iac {

class LeafBlock;
class Diagram;

/// All the values of one simulation of a root block (a Diagram or a lone leaf block):
/// time, continuous and discrete state, parameters, fixed inputs, cached output values and
/// each leaf's scratch. The block tree is flattened once at construction: every leaf input
/// is resolved to the leaf output (or fixed value) that feeds it, through any nesting.
///
/// Output values are computed on demand and cached; any change of time, state, parameters
/// or fixed inputs made through this class invalidates every cache (an epoch counter).
/// Every computed value is checked: a NaN or infinity, or a NumericalFailure thrown by a
/// block, throws SimulationFailure naming the port (or block, or event) and the time, which
/// the Simulator turns into its outcome. Evaluating outputs never allocates.
class Context {
 public:
  explicit Context(const Block& root);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const Block& root() const { return root_; }

  /// Time, s.
  double time() const { return time_; }
  void SetTime(double time);

  /// The whole tree's continuous state: the leaves' states, in depth-first order.
  const Eigen::VectorXd& continuous_state() const { return continuous_; }
  Eigen::VectorXd& mutable_continuous_state();
  const Eigen::VectorXd& discrete_state() const { return discrete_; }
  Eigen::VectorXd& mutable_discrete_state();
  /// One leaf's part of the state (the leaf must be in this context's tree).
  Eigen::VectorBlock<const Eigen::VectorXd> continuous_state(const Block& leaf) const;
  Eigen::VectorBlock<Eigen::VectorXd> mutable_continuous_state(const Block& leaf);
  Eigen::VectorBlock<const Eigen::VectorXd> discrete_state(const Block& leaf) const;
  Eigen::VectorBlock<Eigen::VectorXd> mutable_discrete_state(const Block& leaf);

  const Eigen::VectorXd& parameter(const Block& leaf, std::string_view name) const;
  /// Sets a leaf's numeric parameter; throws std::invalid_argument naming the block, the
  /// parameter and the rule if the value has the wrong size, is not finite or breaks its
  /// sign rule (Parameter::Check).
  void SetParameter(const Block& leaf, std::string_view name, const Eigen::VectorXd& value);

  /// Fixes input `index` of the root block to `value` (size checked).
  void FixInput(int index, const Eigen::VectorXd& value);
  void FixInput(const InputPort& root_input, const Eigen::VectorXd& value);

  /// Value of any output port of any block in the tree (computed if stale).
  const Eigen::VectorXd& Eval(const OutputPort& port) const;
  /// The value of a matrix output as its rows x cols column-major matrix.
  Eigen::Map<const Eigen::MatrixXd> EvalMatrix(const OutputPort& port) const;
  /// Computes every output, sources before consumers (the diagrams' evaluation order).
  void EvalAllOutputs() const;

  const BlockContext& block_context(const Block& leaf) const;
  /// A leaf's scratch, downcast to its type.
  template <class T>
  T& scratch(const Block& leaf) const {
    return block_context(leaf).scratch<T>();
  }

  /// Changes whenever anything an output may depend on changes.
  std::uint64_t epoch() const { return epoch_; }

  // ---- For simulators --------------------------------------------------------------
  struct EventRef {
    int leaf;
    const Event* event;
  };
  /// Every event declared by the tree's leaves.
  const std::vector<EventRef>& events() const { return events_; }
  /// Sets time and the whole continuous state from an integrator's buffer.
  void SetTimeAndContinuousState(double time, const double* x);
  /// xdot of the whole continuous state; `xdot` has its size. Checks finiteness.
  void CalcTimeDerivatives(Eigen::Ref<Eigen::VectorXd> xdot) const;
  /// Applies events that are due together: every handler reads the same pre-event
  /// context; the post-event state is committed after the last one. Checks finiteness.
  /// Returns whether the state changed.
  bool ApplyEvents(const std::vector<const EventRef*>& due);
  /// Throws SimulationFailure naming the first leaf whose continuous state is not finite.
  void CheckContinuousStateFinite() const;

 private:
  friend class BlockContext;
  struct InputSource {
    int output = -1;                         // global output index, or
    const Eigen::VectorXd* fixed = nullptr;  // a fixed value
    int root_input = -1;                     // >= 0 when fed by a root input (maybe unset)
  };
  struct Leaf {
    const LeafBlock* block;
    std::string path;
    int x_offset, x_size, d_offset, d_size;
    int first_output;
    std::vector<InputSource> inputs;
    std::vector<Eigen::VectorXd> parameters;
    std::unique_ptr<BlockScratch> scratch;
    std::unique_ptr<BlockContext> view;
  };
  struct OutputSlot {
    int leaf;
    int port;
    Eigen::VectorXd value;
    std::uint64_t epoch = 0;
  };

  void EnumerateLeaves(const Block& block);
  int ResolveOutput(const OutputPort& port) const;
  void AssignSources(const Block& block, const std::vector<InputSource>& sources);
  void AppendOrder(const Block& block, std::vector<bool>& emitted);
  int leaf_index(const Block& leaf) const;
  const Eigen::VectorXd& EvalOutput(int output) const;
  const Eigen::VectorXd& EvalInput(int leaf, int input) const;
  [[noreturn]] void ThrowUnsetRootInput(int leaf, int input) const;
  [[noreturn]] void ThrowFailure(SimulationOutcome outcome, const std::string& where,
                                 const std::string& what) const;
  /// A NumericalFailure (`failure`) or, for nullptr, a non-finite value of an output.
  [[noreturn, gnu::cold, gnu::noinline]] void ThrowOutputFailure(int output,
                                                                 const char* failure) const;

  const Block& root_;
  double time_ = 0.0;
  std::uint64_t epoch_ = 1;
  Eigen::VectorXd continuous_, discrete_;
  Eigen::VectorXd next_continuous_, next_discrete_;  // event buffers
  std::vector<Leaf> leaves_;
  std::unordered_map<const Block*, int> leaf_of_block_;
  mutable std::vector<OutputSlot> outputs_;
  std::vector<std::unique_ptr<Eigen::VectorXd>> fixed_values_;
  std::vector<Eigen::VectorXd*> root_inputs_;
  std::vector<int> root_outputs_;  // global output index of each root output
  std::vector<bool> root_input_set_;
  std::vector<int> evaluation_order_;
  std::vector<EventRef> events_;
  mutable Eigen::VectorXd derivative_scratch_;
};

// Inline: every input read of every block goes through these three.
inline const Eigen::VectorXd& Context::EvalInput(int leaf, int input) const {
  const InputSource& s = leaves_[leaf].inputs[input];
  if (s.output >= 0) return EvalOutput(s.output);
  if (s.root_input >= 0 && !root_input_set_[s.root_input]) ThrowUnsetRootInput(leaf, input);
  return *s.fixed;
}

inline const Eigen::VectorXd& BlockContext::EvalInput(const InputPort& port) const {
  if (__builtin_expect(&port.block() != owner_, 0)) ThrowForeignInput(port);
  return context_->EvalInput(leaf_, port.index());
}

inline const Eigen::VectorXd& InputPort::Eval(const BlockContext& context) const {
  return context.EvalInput(*this);
}

}  // namespace iac
