#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace iac::cli {

/// One subcommand of `iac` (cli/iac.cc): its parser with its options, registered on the
/// program's parser by the command's Add...Command function, and what it does once the command
/// line is parsed. `run` returns the exit code (cli/usage_error.h) and throws UsageError for a
/// mistake in its input.
struct Subcommand {
  CLI::App* parser = nullptr;
  std::function<int()> run;
};

}  // namespace iac::cli
