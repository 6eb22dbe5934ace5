#pragma once

#include <string>
#include <vector>

#include "framework/leaf_block.h"

namespace iac {

/// y = sum_k s_k u_k: inputs "u0", "u1", ... of equal size, each with a sign s_k (+1 or -1),
/// e.g. Adder("error", 2, {+1, -1}) computes u0 - u1.
class Adder : public LeafBlock {
 public:
  Adder(std::string name, int size, std::vector<double> signs);
  /// All signs +1.
  Adder(std::string name, int num_inputs, int size);

 private:
  std::vector<double> signs_;
  std::vector<const InputPort*> inputs_;
};

}  // namespace iac
