#pragma once

#include <string>
#include <vector>

#include "framework/leaf_block.h"

namespace iac {

/// Concatenates inputs "u0", "u1", ... (of the given sizes) into output "y".
class Mux : public LeafBlock {
 public:
  Mux(std::string name, std::vector<int> input_sizes);

 private:
  std::vector<const InputPort*> inputs_;
};

}  // namespace iac
