#pragma once

#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"

namespace iac::cli {

/// `iac plot DIR`: renders the paper's Figs. 2-9 (and the extended-law twins, rho(G) and
/// the error of every run) from DIR/*.csv into DIR/figures/ as PNG and SVG with gnuplot.
/// Figures whose runs are missing are skipped with a note; the obstacle and the release
/// time come from DIR/fig4.scenario.yaml and DIR/fig8.scenario.yaml. Then the animation of
/// every run with its stills and DIR/index.html (AnimateDirectory). A folder written by
/// `iac sweep` (it holds sweep.csv) gets the sweep's figures instead (cli/sweep_plot.h).
/// Returns the exit code: 1 if nothing was written or anything failed.
/// `packages`: the folders of the URDF meshes' packages, by name (--package-path).
int PlotDirectory(const std::string& dir, const std::map<std::string, std::string>& packages = {});

/// `iac plot DIR`: PlotDirectory.
Subcommand AddPlotCommand(CLI::App& iac);

}  // namespace iac::cli
