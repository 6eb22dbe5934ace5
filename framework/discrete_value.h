#pragma once

#include <string>
#include <type_traits>

#include "framework/state_group.h"

namespace iac {

/// A discrete state group holding one small typed value: a flag (bool) or a counter (int).
/// It is stored as one element of the block's discrete state (0/1 for bool, the exact
/// integer for int: every int is exact in a double), so it takes part in event updates,
/// the finiteness check and the "did the state change" test like any state; the handle
/// converts, so a block never compares doubles with 0.5.
template <class T>
class DiscreteValue : public StateGroup {
  static_assert(std::is_same_v<T, bool> || std::is_same_v<T, int>,
                "DiscreteValue holds a bool or an int");

 public:
  DiscreteValue(const Block* block, std::string name, int offset)
      : StateGroup(block, Kind::kDiscrete, std::move(name), offset, 1, 1) {}

  T Get(const BlockContext& context) const { return FromDouble(*Data(context)); }
  void Set(StateUpdate& next, T value) const { *Data(next) = static_cast<double>(value); }
  void Set(Context& context, T value) const { *Data(context) = static_cast<double>(value); }

 private:
  static T FromDouble(double stored) {
    if constexpr (std::is_same_v<T, bool>) {
      return stored != 0.0;
    } else {
      return static_cast<int>(stored);
    }
  }
};

}  // namespace iac
