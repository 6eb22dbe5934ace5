#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "plant/model/robot_model_error.h"

namespace iac::cli {

/// A command-line mistake (unknown scenario, bad key or value, bad file): exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Exit codes of `iac`: 0 success; 1 a run or a tool failed; 2 a usage error; 128 + the
/// signal's number when SIGINT or SIGTERM stopped a run (130, 143).
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/// `read()`, with a mistake in what it reads made a UsageError (exit 2): the one mapping of
/// the commands' input errors. An InputError or any other std::invalid_argument keeps its
/// message (a positioned one names its file itself); a RobotModelError gets `robot_prefix`
/// before it (e.g. "FILE: ", the scenario that named the robot).
template <typename Read>
auto ReadInput(Read&& read, const std::string& robot_prefix = "") -> decltype(read()) {
  try {
    return std::forward<Read>(read)();
  } catch (const RobotModelError& e) {
    throw UsageError(robot_prefix + e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace iac::cli
