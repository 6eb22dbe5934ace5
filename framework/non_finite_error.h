#pragma once

#include <stdexcept>
#include <string>

namespace iac {

/// Thrown when a port value, a time derivative or an event update of a block is NaN or
/// infinite. The message names the block and port and the time. The Simulator catches it
/// and stops with a report instead of integrating garbage.
class NonFiniteError : public std::runtime_error {
 public:
  NonFiniteError(const std::string& what, double time) : std::runtime_error(what), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

}  // namespace iac
