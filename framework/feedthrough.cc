#include "framework/feedthrough.h"

#include <algorithm>

#include "framework/port.h"

namespace iac {

Feedthrough Feedthrough::From(std::initializer_list<const InputPort*> inputs) {
  std::vector<int> indices;
  for (const InputPort* port : inputs) indices.push_back(port->index());
  return Feedthrough(false, std::move(indices));
}

bool Feedthrough::depends_on(int input) const {
  return all_ || std::find(inputs_.begin(), inputs_.end(), input) != inputs_.end();
}

}  // namespace iac
