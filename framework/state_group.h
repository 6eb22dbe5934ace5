#pragma once

#include <string>

#include <Eigen/Core>

namespace iac {

class Block;
class BlockContext;
class Context;
class StateUpdate;

/// A named group of a leaf block's continuous or discrete state: a vector, or a
/// rows() x cols() matrix stored column-major, at a fixed place in the block's state. A
/// block declares as many groups as it has quantities (LeafBlock::DeclareContinuousState,
/// DeclareDiscreteState, ...), keeps the handles, and reads and writes every quantity
/// through its handle: no hand-kept offsets. Every accessor checks that the context or
/// update belongs to the group's block (std::logic_error otherwise).
class StateGroup {
 public:
  enum class Kind { kContinuous, kDiscrete };

  StateGroup(const Block* block, Kind kind, std::string name, int offset, int rows, int cols)
      : block_(block),
        kind_(kind),
        name_(std::move(name)),
        offset_(offset),
        rows_(rows),
        cols_(cols) {}
  virtual ~StateGroup() = default;

  Kind kind() const { return kind_; }
  const std::string& name() const { return name_; }
  /// Offset of the group within its block's continuous (or discrete) state.
  int offset() const { return offset_; }
  int size() const { return rows_ * cols_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }

  /// The value in a context (pre-event values inside an event handler).
  Eigen::Map<const Eigen::VectorXd> Get(const BlockContext& context) const;
  Eigen::Map<const Eigen::MatrixXd> GetMatrix(const BlockContext& context) const;
  /// The post-event value, inside an event handler (starts equal to the pre-event value).
  Eigen::Map<Eigen::VectorXd> Mutable(StateUpdate& next) const;
  Eigen::Map<Eigen::MatrixXd> MutableMatrix(StateUpdate& next) const;
  /// The value in a context outside a simulation step (setting up a run, tests); every
  /// cached output of the context is invalidated.
  Eigen::Map<Eigen::VectorXd> Mutable(Context& context) const;
  Eigen::Map<Eigen::MatrixXd> MutableMatrix(Context& context) const;
  /// Continuous groups only: this group's part of the block's xdot, in
  /// LeafBlock::CalcTimeDerivatives.
  Eigen::Map<Eigen::VectorXd> Derivative(Eigen::Ref<Eigen::VectorXd> xdot) const;
  Eigen::Map<Eigen::MatrixXd> DerivativeMatrix(Eigen::Ref<Eigen::VectorXd> xdot) const;

 protected:
  const double* Data(const BlockContext& context) const;
  double* Data(StateUpdate& next) const;
  double* Data(Context& context) const;
  std::string Describe() const;

 private:
  const Block* block_;
  Kind kind_;
  std::string name_;
  int offset_, rows_, cols_;
};

}  // namespace iac
