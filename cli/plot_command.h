#pragma once

#include <string>

namespace iac::cli {

/// `iac plot DIR`: renders the paper's Figs. 2-9 (and the extended-law twins, rho(G) and
/// the error of every run) from DIR/*.csv into DIR/figures/ as PNG and SVG with gnuplot.
/// Figures whose runs are missing are skipped with a note; the obstacle and the release
/// time come from DIR/fig4.scenario.yaml and DIR/fig8.scenario.yaml. Returns the exit code.
int PlotDirectory(const std::string& dir);

}  // namespace iac::cli
