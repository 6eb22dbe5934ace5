#include "framework/feedthrough.h"

#include <algorithm>

namespace iac {

bool Feedthrough::depends_on(int input) const {
  return all_ || std::find(inputs_.begin(), inputs_.end(), input) != inputs_.end();
}

}  // namespace iac
