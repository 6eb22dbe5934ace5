#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace iac::cli {

/// Runs `argv` (searched on PATH) and returns its exit status; -1 if it could not start.
int Spawn(const std::vector<std::string>& argv);

/// The folder of the gnuplot scripts: $IAC_PLOT_DIR, else the installed copy next to this
/// program (<prefix>/share/iac/plot), else the source tree's scripts/plot.
std::filesystem::path PlotScriptDir();

/// Throws std::runtime_error saying what to install unless gnuplot runs with the pngcairo
/// and svg terminals and `scripts` holds common.gp.
void RequireGnuplot(const std::filesystem::path& scripts);

/// A string literal for gnuplot's -e (single-quoted; single quotes are doubled).
std::string GnuplotString(const std::string& text);

}  // namespace iac::cli
