#pragma once

#include <string>

namespace iac::cli {

/// `iac plot DIR` on a folder written by `iac sweep` (it holds sweep.csv): renders with
/// gnuplot, into DIR/figures/ as PNG and SVG,
///   sweep.png      the RMS tracking error (log scale) and the time each run reached (its
///                  divergence time, or the duration) against the first numeric dispersed
///                  key, one curve per combination of the other keys (e.g. law x
///                  adaptation); diverged runs marked; points instead of curves when the key
///                  is drawn at random; without a numeric key, against the first key's values;
///   sweep-map.png  when two numeric keys are dispersed: a map of the RMS error over both,
///                  one panel per combination of the other keys.
/// The curves' data go to DIR/figures/sweep-data/ (whitespace-separated, one file per curve).
/// Failed runs (no figures) are left out with a note. Returns the exit code.
int PlotSweepDirectory(const std::string& dir);

}  // namespace iac::cli
