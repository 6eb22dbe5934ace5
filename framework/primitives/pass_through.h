#pragma once

#include <string>

#include "framework/leaf_block.h"

namespace iac {

/// y = u, with direct feedthrough (input "u", output "y", both of `size`).
class PassThrough : public LeafBlock {
 public:
  PassThrough(std::string name, int size);

 private:
  const InputPort* u_;
};

}  // namespace iac
