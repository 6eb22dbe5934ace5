#pragma once

#include <string>
#include <vector>

#include "framework/leaf_block.h"

namespace iac {

/// Splits input "u" into outputs "y0", "y1", ... of the given sizes.
class Demux : public LeafBlock {
 public:
  Demux(std::string name, std::vector<int> output_sizes);
};

}  // namespace iac
