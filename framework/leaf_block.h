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
#include "framework/discrete_value.h"
#include "framework/event.h"
#include "framework/feedthrough.h"
#include "framework/parameter.h"
#include "framework/state_group.h"
#include "framework/state_update.h"

namespace iac {

/// Computes a vector output's value from a block's context. `out` has the port's size.
using OutputCalc =
    std::function<void(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out)>;
/// Computes a matrix output's value; `out` has the port's shape (column-major).
using MatrixOutputCalc =
    std::function<void(const BlockContext& context, Eigen::Map<Eigen::MatrixXd> out)>;

/// Base of every block that is not a diagram. A leaf block declares, in its constructor,
/// its ports, state groups, parameters and events, and keeps the handles the declarations
/// return; its calc functions and event handlers read everything through those handles
/// (`u_->Eval(context)`, `omega_->Get(context)`, `k0_->Scalar(context)`). It overrides
/// CalcTimeDerivatives when it has continuous state. See framework/README.md for the
/// rules; the smallest complete example is framework/primitives/gain.h.
class LeafBlock : public Block {
 public:
  bool HasDirectFeedthrough(int input, int output) const override;

  int num_continuous_states() const { return static_cast<int>(initial_continuous_.size()); }
  int num_discrete_states() const { return static_cast<int>(initial_discrete_.size()); }
  /// Every group's initial value, concatenated in declaration order.
  const Eigen::VectorXd& initial_continuous_state() const { return initial_continuous_; }
  const Eigen::VectorXd& initial_discrete_state() const { return initial_discrete_; }
  /// The state group called `name`; throws naming the block and its groups if absent.
  const StateGroup& state_group(std::string_view name) const;

  int num_parameters() const { return static_cast<int>(parameters_.size()); }
  const Parameter& parameter(int index) const { return *parameters_.at(index); }
  /// The parameter called `name`; throws naming the block and its parameters if absent.
  const Parameter& parameter(std::string_view name) const;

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
    return AddInput(std::move(name), size, 1);
  }
  /// An input carrying a rows x cols matrix (column-major; read with EvalMatrix).
  const InputPort& DeclareMatrixInput(std::string name, int rows, int cols) {
    return AddInput(std::move(name), rows, cols);
  }
  const OutputPort& DeclareOutput(std::string name, int size, OutputCalc calc,
                                  Feedthrough feedthrough = Feedthrough::All());
  /// An output computed by a const member function: DeclareOutput("y", n, &MyBlock::CalcY).
  template <class B>
  const OutputPort& DeclareOutput(std::string name, int size,
                                  void (B::*calc)(const BlockContext&, Eigen::Ref<Eigen::VectorXd>)
                                      const,
                                  Feedthrough feedthrough = Feedthrough::All()) {
    const B* self = static_cast<const B*>(this);
    return DeclareOutput(
        std::move(name), size,
        [self, calc](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { (self->*calc)(c, y); },
        std::move(feedthrough));
  }
  /// An output carrying a rows x cols matrix (column-major).
  const OutputPort& DeclareMatrixOutput(std::string name, int rows, int cols, MatrixOutputCalc calc,
                                        Feedthrough feedthrough = Feedthrough::All());
  template <class B>
  const OutputPort& DeclareMatrixOutput(std::string name, int rows, int cols,
                                        void (B::*calc)(const BlockContext&,
                                                        Eigen::Map<Eigen::MatrixXd>) const,
                                        Feedthrough feedthrough = Feedthrough::All()) {
    const B* self = static_cast<const B*>(this);
    return DeclareMatrixOutput(
        std::move(name), rows, cols,
        [self, calc](const BlockContext& c, Eigen::Map<Eigen::MatrixXd> y) { (self->*calc)(c, y); },
        std::move(feedthrough));
  }

  /// A named group of continuous state with its initial value (a vector, or a matrix).
  const StateGroup& DeclareContinuousState(std::string name, const Eigen::VectorXd& initial);
  const StateGroup& DeclareContinuousMatrixState(std::string name, const Eigen::MatrixXd& initial);
  /// A named group of discrete state with its initial value (a vector, or a matrix).
  const StateGroup& DeclareDiscreteState(std::string name, const Eigen::VectorXd& initial);
  const StateGroup& DeclareDiscreteMatrixState(std::string name, const Eigen::MatrixXd& initial);
  /// A discrete flag or counter (see DiscreteValue).
  template <class T>
  const DiscreteValue<T>& DeclareDiscreteValue(std::string name, T initial) {
    auto group = std::make_unique<DiscreteValue<T>>(this, std::move(name), num_discrete_states());
    const DiscreteValue<T>& handle = *group;
    AddGroup(std::move(group), Eigen::VectorXd::Constant(1, static_cast<double>(initial)));
    return handle;
  }

  /// A numeric parameter; Context::SetParameter enforces finiteness and `sign`.
  const Parameter& DeclareParameter(std::string name, const Eigen::VectorXd& default_value,
                                    ParameterSign sign = ParameterSign::kAny);
  /// A scalar parameter.
  const Parameter& DeclareScalarParameter(std::string name, double default_value,
                                          ParameterSign sign = ParameterSign::kAny) {
    return DeclareParameter(std::move(name), Eigen::VectorXd::Constant(1, default_value), sign);
  }

  /// Once when a simulation starts (Simulator's first AdvanceTo), before any other event.
  void DeclareInitializationEvent(std::string name, EventHandler handler);
  /// t_k = offset + k * period, k >= 0. Requires period > 0 and offset >= 0.
  void DeclarePeriodicEvent(std::string name, double period, double offset, EventHandler handler);
  /// An event at every listed time (any order; duplicates are merged; negative times rejected).
  void DeclareEventTimes(std::string name, std::vector<double> times, EventHandler handler);
  /// An event after every integration step and once at the initial time.
  void DeclarePerStepEvent(std::string name, EventHandler handler);
  /// An EventHandler calling a const member function: Bind(&MyBlock::Reset).
  template <class B>
  EventHandler Bind(void (B::*handler)(const BlockContext&, StateUpdate&) const) const {
    const B* self = static_cast<const B*>(this);
    return [self, handler](const BlockContext& pre, StateUpdate& next) {
      (self->*handler)(pre, next);
    };
  }

 private:
  void AddGroup(std::unique_ptr<StateGroup> group, const Eigen::VectorXd& initial);
  void AddEvent(Event event);

  std::vector<OutputCalc> output_calcs_;
  std::vector<Feedthrough> feedthrough_;
  std::vector<std::unique_ptr<StateGroup>> groups_;
  Eigen::VectorXd initial_continuous_ = Eigen::VectorXd::Zero(0);
  Eigen::VectorXd initial_discrete_ = Eigen::VectorXd::Zero(0);
  std::vector<std::unique_ptr<Parameter>> parameters_;
  std::vector<Event> events_;
};

}  // namespace iac
