#pragma once

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"

namespace iac::cli {

/// `iac dot NAME|FILE [--depth N] [--all]`: the scenario's block graph as Graphviz DOT on
/// stdout, its subdiagrams opened to `--depth` levels (-1: all), edges labelled with the
/// paper's symbols, each block drawn with only the ports that carry a connection, so that
/// the picture reads like the paper's Fig. 1. `--all` draws every port and the
/// instrumentation (logger, diagnostics) too.
Subcommand AddDotCommand(CLI::App& iac);

}  // namespace iac::cli
