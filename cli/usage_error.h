#pragma once

#include <stdexcept>

namespace iac::cli {

/// A command-line mistake (unknown scenario, bad key or value, bad file): exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Exit codes of `iac`: 0 success; 1 a run or a tool failed; 2 a usage error; 128 + the
/// signal's number when SIGINT or SIGTERM stopped a run (130, 143).
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

}  // namespace iac::cli
