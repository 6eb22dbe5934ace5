#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"

namespace iac::cli {

/// Prints the old flat `--set` keys with the key paths they stand for and, when `name` is
/// not empty, their values in that scenario (for `iac keys` and `iac run --help-keys`).
int PrintKeys(const std::string& name);

/// `iac keys [NAME]`: PrintKeys.
Subcommand AddKeysCommand(CLI::App& iac);

}  // namespace iac::cli
