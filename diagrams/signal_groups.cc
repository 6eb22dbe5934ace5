#include "diagrams/signal_groups.h"

namespace iac {

std::vector<std::string> SignalGroupNames() {
  return {"tracking",  "torques",  "accelerations", "momentum",   "state",     "payloads",
          "loop_gain", "singular", "estimate",      "true_model", "innovation"};
}

}  // namespace iac
