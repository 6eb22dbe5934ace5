#pragma once

#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/sweep/sweep_plan.h"
#include "diagrams/sweep/sweep_spec.h"
#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_node.h"

namespace iac {

/// Reads a sweep file (the format: scenarios/README.md, "Sweeps") into a SweepPlan, checked
/// whole before anything runs. Mistakes are InputErrors at the sweep file's line and column,
/// as the scenario reader's are: an unknown or misspelt key, a wrong type, an empty grid, a
/// bad distribution (low >= high, sd <= 0, a truncation with no probability), a key
/// dispersed twice. Every key path is checked against the base scenario by applying each
/// value to it and reading it with ScenarioReader: an unknown key path is reported at the
/// key, a value the scenario rejects at the value (with the scenario reader's message). Last,
/// every run's scenario is read once, so that a combination of valid values that does not
/// fit (a step longer than a sample period) stops the sweep before it starts.
class SweepReader {
 public:
  /// The most runs a sweep may have (its every run is read before it starts: about 3 ms each
  /// for a planar scenario, so this is most of an hour).
  static constexpr long long kMaxRuns = 1'000'000;

  static SweepPlan ReadFile(const std::string& path, const PathPolicy& policy = {});
  /// The same for `text`, read as the file `source` in folder `directory`. A sweep of more
  /// than `max_runs` runs (at most kMaxRuns) is rejected before any run is read (the fuzz
  /// target bounds its inputs' cost so).
  static SweepPlan ReadText(const std::string& text, const std::string& source,
                            const std::string& directory, const PathPolicy& policy = {},
                            long long max_runs = kMaxRuns);

 private:
  /// A key of `set`, `grid` or `random.draws`, where it was written, and its value.
  struct Entry {
    std::string path;      // as written
    std::string resolved;  // old flat keys resolved
    int line, column;      // of the key
    YamlNode value;
  };

  SweepReader(std::string directory, const PathPolicy& policy, long long max_runs)
      : directory_(std::move(directory)), policy_(policy), max_runs_(max_runs) {}
  SweepPlan Read(const YamlNode& root, const std::string& source);
  void ReadBase(const YamlNode& node);
  void ReadSets(const YamlNode& node);
  void ReadGrid(const YamlNode& node);
  void ReadRandom(const YamlNode& node);
  SweepDistribution ReadDistribution(const YamlNode& node) const;
  std::vector<Entry> Entries(const YamlNode& map) const;
  InputError KeyError(const Entry& entry, const std::string& message) const;
  void CheckRunCount(const YamlNode& root) const;
  void CheckKey(const Entry& entry, const std::string& yaml, std::size_t sets_before) const;
  SweepPlan CheckSets() const;
  InputError Misfit(const InputError& error, const Entry& entry, const YamlNode& at,
                    const std::string& label) const;
  void CheckValue(const SweepPlan& plan, const Entry& entry, const YamlNode& at,
                  const std::string& yaml, const std::string& label) const;
  void CheckEveryValue(const SweepPlan& plan) const;
  void CheckEveryRun(const SweepPlan& plan, const YamlNode& root) const;

  std::string directory_;
  PathPolicy policy_;
  long long max_runs_;
  SweepSpec spec_;
  YAML::Node defaults_;  // the base scenario resolved: where indices into defaults start
  std::vector<Entry> sets_, grid_, draws_;
};

}  // namespace iac
