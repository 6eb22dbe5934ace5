#pragma once

#include <string>

#include <Eigen/Core>

namespace iac {

class Block;
class BlockContext;

/// Whether a port carries values into or out of its block.
enum class PortDirection { kInput, kOutput };

/// A named port of a block carrying a fixed-size vector or a fixed-shape matrix. Ports are
/// structure: they hold no values (values live in a Context). A matrix port carries its
/// rows() x cols() matrix in COLUMN-MAJOR order (Eigen's default), the one storage order
/// of every matrix port; a vector port is a matrix with one column.
class Port {
 public:
  Port(const Block* block, PortDirection direction, int index, std::string name, int rows, int cols)
      : block_(block),
        direction_(direction),
        index_(index),
        name_(std::move(name)),
        rows_(rows),
        cols_(cols) {}

  const Block& block() const { return *block_; }
  PortDirection direction() const { return direction_; }
  /// Position among the block's ports of this direction (declaration order).
  int index() const { return index_; }
  const std::string& name() const { return name_; }
  /// Number of scalar elements carried by the port: rows() * cols().
  int size() const { return rows_ * cols_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// "block_path.port_name", e.g. "controller/estimator.z"; used in every error message.
  std::string path() const;

 private:
  const Block* block_;
  PortDirection direction_;
  int index_;
  std::string name_;
  int rows_, cols_;
};

/// An input port: fed by exactly one output port, an exported diagram input, or a fixed
/// value. A leaf block keeps the handle DeclareInput returns and reads its value with
/// Eval, never by index, so reordering declarations cannot make it read another signal.
class InputPort : public Port {
 public:
  InputPort(const Block* block, int index, std::string name, int rows, int cols)
      : Port(block, PortDirection::kInput, index, std::move(name), rows, cols) {}

  /// The value feeding this port, computing upstream outputs if they are stale. `context`
  /// must be this port's block's (checked: std::logic_error otherwise).
  const Eigen::VectorXd& Eval(const BlockContext& context) const;
  /// The value as a rows() x cols() column-major matrix.
  Eigen::Map<const Eigen::MatrixXd> EvalMatrix(const BlockContext& context) const;
};

/// An output port: computed by its block from the context, on demand and cached.
class OutputPort : public Port {
 public:
  OutputPort(const Block* block, int index, std::string name, int rows, int cols)
      : Port(block, PortDirection::kOutput, index, std::move(name), rows, cols) {}
};

}  // namespace iac
