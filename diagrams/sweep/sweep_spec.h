#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "diagrams/sweep/sweep_distribution.h"

namespace iac {

/// A sweep file as data (the format: scenarios/README.md, "Sweeps"), as SweepReader reads
/// it: a base scenario, values set on it, and the dispersions that make its runs. Values
/// are kept as YAML text and applied to the base scenario's tree as `--set` overrides are
/// (diagrams/yaml/yaml_overrides.h), so a sweep reaches every key path a scenario has.
struct SweepSpec {
  /// Which runs keep their files (CSV, summary, scenario) under DIR/runs/NNNN/.
  enum class Retention {
    kNone,    ///< none: the table only
    kFailed,  ///< the runs that diverged or failed
    kAll,     ///< every run
  };

  /// A value of the base scenario: `set: {PATH: VALUE}`.
  struct Assignment {
    std::string path;  ///< a key path or an old flat key, as written
    std::string yaml;  ///< the value as YAML text
  };

  /// One grid key: its values, in file order.
  struct GridAxis {
    std::string path;                 ///< as written; names the table's column
    std::vector<std::string> yaml;    ///< each value as YAML text (flow style)
    std::vector<std::string> labels;  ///< each value for the table (a scalar's own text)
  };

  /// One random key: a fresh draw per run.
  struct Draw {
    std::string path;  ///< as written; names the table's column
    SweepDistribution distribution;
  };

  std::string name;            ///< the sweep's name (the file's stem unless it says)
  std::string file;            ///< the sweep file
  std::string base_file;       ///< the base scenario's file
  std::string base_text;       ///< its contents, read once
  std::string base_directory;  ///< the folder its relative paths are resolved in
  std::vector<Assignment> sets;
  std::vector<GridAxis> grid;  ///< the Cartesian product, last key fastest
  int samples = 1;             ///< random samples per grid point (1 without `random`)
  std::uint64_t seed = 0;      ///< the sweep's seed; run i's is SplitMix64::Derive(seed, i)
  std::vector<Draw> draws;     ///< drawn in file order from the run's seed
  Retention retention = Retention::kNone;
};

}  // namespace iac
