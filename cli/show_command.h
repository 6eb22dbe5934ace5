#pragma once

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"

namespace iac::cli {

/// `iac show NAME|FILE [--set path=value]...`: the scenario resolved (every default filled
/// in) as YAML on stdout; `iac show NAME > f.yaml && iac run f.yaml` runs exactly NAME.
Subcommand AddShowCommand(CLI::App& iac);

}  // namespace iac::cli
