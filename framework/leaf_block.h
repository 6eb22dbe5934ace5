#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/block.h"
#include "framework/block_context.h"
#include "framework/block_scratch.h"
#include "framework/context.h"
#include "framework/event.h"
#include "framework/feedthrough.h"

namespace iac {

/// Computes an output port's value from a block's context. `out` has the port's size.
using OutputCalc =
    std::function<void(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out)>;

/// Base of every block that is not a diagram. A leaf block declares, in its constructor,
/// its ports (with the calc function and direct feedthrough of each output), its
/// continuous and discrete state (with initial values), numeric parameters (with defaults)
/// and events; it overrides CalcTimeDerivatives when it has continuous state.
/// The smallest complete example is framework/primitives/gain.h.
class LeafBlock : public Block {
 public:
  bool HasDirectFeedthrough(int input, int output) const override;

  int num_continuous_states() const { return static_cast<int>(initial_continuous_.size()); }
  int num_discrete_states() const { return static_cast<int>(initial_discrete_.size()); }
  const Eigen::VectorXd& initial_continuous_state() const { return initial_continuous_; }
  const Eigen::VectorXd& initial_discrete_state() const { return initial_discrete_; }

  int num_parameters() const { return static_cast<int>(parameter_names_.size()); }
  const std::string& parameter_name(int index) const { return parameter_names_.at(index); }
  const Eigen::VectorXd& default_parameter(int index) const {
    return parameter_defaults_.at(index);
  }
  /// Index of the parameter called `name`; throws naming the block and its parameters.
  int parameter_index(std::string_view name) const;

  const std::vector<Event>& events() const { return events_; }

  /// xdot = f(t, x, xd, u, p) of the block's continuous state; `xdot` has its size.
  virtual void CalcTimeDerivatives(const BlockContext& context,
                                   Eigen::Ref<Eigen::VectorXd> xdot) const;
  /// Working memory for one context; nullptr (the default) when the block needs none.
  virtual std::unique_ptr<BlockScratch> AllocateScratch() const { return nullptr; }

  void CalcOutput(int output, const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) const {
    output_calcs_[output](context, out);
  }

 protected:
  explicit LeafBlock(std::string name) : Block(std::move(name)) {}

  const InputPort& DeclareInput(std::string name, int size) {
    return AddInput(std::move(name), size);
  }
  const OutputPort& DeclareOutput(std::string name, int size, OutputCalc calc,
                                  Feedthrough feedthrough = Feedthrough::All());
  /// Declares the block's continuous state (once) with its initial value.
  void DeclareContinuousState(const Eigen::VectorXd& initial);
  /// Declares the block's discrete state (once) with its initial value.
  void DeclareDiscreteState(const Eigen::VectorXd& initial);
  /// Declares a numeric parameter; returns its index for BlockContext::parameter.
  int DeclareParameter(std::string name, const Eigen::VectorXd& default_value);
  /// t_k = offset + k * period, k >= 0. Requires period > 0 and offset >= 0.
  void DeclarePeriodicEvent(double period, double offset, EventHandler handler);
  /// An event at every listed time (any order; duplicates are merged; negative times rejected).
  void DeclareEventTimes(std::vector<double> times, EventHandler handler);
  /// An event after every integration step and once at the initial time.
  void DeclarePerStepEvent(EventHandler handler);

 private:
  std::vector<OutputCalc> output_calcs_;
  std::vector<Feedthrough> feedthrough_;
  Eigen::VectorXd initial_continuous_;
  Eigen::VectorXd initial_discrete_;
  bool continuous_declared_ = false;
  bool discrete_declared_ = false;
  std::vector<std::string> parameter_names_;
  std::vector<Eigen::VectorXd> parameter_defaults_;
  std::vector<Event> events_;
};

}  // namespace iac
