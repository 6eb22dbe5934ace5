#pragma once

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"

namespace iac::cli {

/// `iac list`: one line per shipped scenario, its name and description (an invalid one says
/// so and why).
Subcommand AddListCommand(CLI::App& iac);

}  // namespace iac::cli
