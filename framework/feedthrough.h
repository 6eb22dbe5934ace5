#pragma once

#include <initializer_list>
#include <vector>

namespace iac {

class InputPort;

/// Which inputs an output depends on *at the same instant* (direct feedthrough). Outputs
/// that depend only on state (integrators, sample-and-holds, a plant's pose) declare
/// None(), which is what breaks algebraic loops. The default is All().
class Feedthrough {
 public:
  /// Depends on every input port of the block (the conservative default).
  static Feedthrough All() { return Feedthrough(true, {}); }
  /// Depends on no input: the output is a function of time, state and parameters only.
  static Feedthrough None() { return Feedthrough(false, {}); }
  /// Depends on the listed input ports (handles from DeclareInput) only.
  static Feedthrough From(std::initializer_list<const InputPort*> inputs);

  bool depends_on(int input) const;

 private:
  Feedthrough(bool all, std::vector<int> inputs) : all_(all), inputs_(std::move(inputs)) {}
  bool all_;
  std::vector<int> inputs_;
};

}  // namespace iac
