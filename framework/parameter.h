#pragma once

#include <string>

#include <Eigen/Core>

namespace iac {

class Block;
class BlockContext;
class Context;

/// The values a numeric parameter accepts besides being finite (always required).
enum class ParameterSign {
  kAny,
  kNonNegative,  ///< every element >= 0
  kPositive,     ///< every element > 0
};

/// A numeric parameter of a leaf block: a name, a default value and the rule its values
/// obey. Its value lives in a Context; Context::SetParameter checks the rule there, so a
/// calc function never sees a bad value and needs no check of its own. A block keeps the
/// handle DeclareParameter returns and reads the value with Eval.
class Parameter {
 public:
  Parameter(const Block* block, int index, std::string name, Eigen::VectorXd default_value,
            ParameterSign sign);

  const std::string& name() const { return name_; }
  int index() const { return index_; }
  int size() const { return static_cast<int>(default_value_.size()); }
  const Eigen::VectorXd& default_value() const { return default_value_; }

  /// The value in `context`, which must be this parameter's block's.
  const Eigen::VectorXd& Eval(const BlockContext& context) const;
  /// Element 0 of the value (for scalar parameters).
  double Scalar(const BlockContext& context) const { return Eval(context)[0]; }
  /// Throws std::invalid_argument naming the block, the parameter, the value and the rule
  /// when `value` has the wrong size, is not finite or breaks the sign rule.
  void Check(const Eigen::VectorXd& value) const;

 private:
  const Block* block_;
  int index_;
  std::string name_;
  Eigen::VectorXd default_value_;
  ParameterSign sign_;
};

}  // namespace iac
