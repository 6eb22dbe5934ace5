#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "diagrams/scenario/robot_cache.h"
#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/sweep/sweep_spec.h"

namespace iac {

/// One run of a sweep: its index, its seed and its dispersed values.
struct SweepPoint {
  int index = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> yaml;    ///< per dispersed key, the value applied (YAML text)
  std::vector<std::string> labels;  ///< per dispersed key, the value as the table writes it
};

/// The runs of a sweep: run i is grid point i / samples (the Cartesian product of the grid's
/// values, last key fastest) with random sample i % samples, whose draws come from the run's
/// own seed SplitMix64::Derive(seed, i) in file order. So every run is a pure function of
/// the sweep file and its index: any thread or rank can compute any run, in any order.
/// Immutable after construction and safe to share between threads.
class SweepPlan {
 public:
  /// Reads the base scenario with the sweep's `set` values (throws InputError as
  /// ScenarioReader does, positioned in the base file or at `--set PATH`).
  SweepPlan(SweepSpec spec, PathPolicy policy);

  const SweepSpec& spec() const { return spec_; }
  /// The base scenario with the `set` values: what every run starts from.
  const Scenario& base() const { return base_; }
  int size() const { return size_; }
  /// The dispersed keys as written: the grid's, then the random draws'.
  const std::vector<std::string>& keys() const { return keys_; }

  SweepPoint Point(int index) const;
  /// The scenario of a run: the base with the `set` values and the point's values applied,
  /// named as the base. Throws InputError if a value does not fit the scenario.
  Scenario ScenarioOf(const SweepPoint& point) const;
  /// The base scenario with `values` (key path, YAML text) applied after the `set` values.
  /// The base's text is in memory and its robots are loaded once for the whole sweep (in
  /// robots()), so a run reads no file.
  Scenario Read(const std::vector<std::pair<std::string, std::string>>& values) const;

  /// The robots of the sweep's runs, shared by every copy of the plan.
  RobotCache& robots() const { return *robots_; }

  /// A 64-bit FNV-1a hash of what decides the runs' results: the resolved base scenario,
  /// the dispersed keys, the grid's values, the distributions, samples and seed. A resumed
  /// sweep must have the fingerprint of the one that wrote the journal.
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  std::uint64_t Fingerprint() const;

  SweepSpec spec_;
  PathPolicy policy_;
  std::shared_ptr<RobotCache> robots_ = std::make_shared<RobotCache>();
  std::vector<std::string> keys_;
  int size_ = 0;
  std::string unnamed_base_name_;  // the base file's stem if it has no `name`
  Scenario base_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace iac
