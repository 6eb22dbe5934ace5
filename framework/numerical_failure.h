#pragma once

#include <stdexcept>
#include <string>

namespace iac {

/// What a block throws from a calc function, a time derivative or an event handler when
/// its numerics fail (a factorization that fails, a matrix that is not positive definite,
/// a Simbody error). The message says what failed, without the block's name or the time:
/// the Context adds both, and the Simulator ends the run with a SimulationOutcome instead
/// of propagating it. Misuse (bad sizes, bad settings) is std::invalid_argument or
/// std::logic_error instead, and is rejected while building.
class NumericalFailure : public std::runtime_error {
 public:
  explicit NumericalFailure(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace iac
