#include "diagrams/sweep/sweep_plan.h"

#include <filesystem>

#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/scenario_writer.h"
#include "diagrams/sweep/split_mix64.h"
#include "diagrams/yaml/yaml_node.h"
#include "diagrams/yaml/yaml_overrides.h"
#include "framework/number_text.h"

namespace iac {

namespace {

/// FNV-1a, 64 bits, over `text` continuing from `hash`.
std::uint64_t Fnv1a(const std::string& text, std::uint64_t hash) {
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001B3ull;
  }
  return hash;
}

}  // namespace

SweepPlan::SweepPlan(SweepSpec spec, PathPolicy policy) : spec_(std::move(spec)), policy_(policy) {
  long long size = spec_.samples;
  for (const SweepSpec::GridAxis& axis : spec_.grid) {
    keys_.push_back(axis.path);
    size *= static_cast<long long>(axis.yaml.size());
  }
  for (const SweepSpec::Draw& draw : spec_.draws) keys_.push_back(draw.path);
  size_ = static_cast<int>(size);  // SweepReader bounds it
  // As ScenarioReader::ReadFile: a file without a name is named after itself.
  const YAML::Node tree = YamlNode::ParseText(spec_.base_text, spec_.base_file);
  if (!tree.IsMap() || !tree["name"]) {
    unnamed_base_name_ = std::filesystem::path(spec_.base_file).stem().string();
  }
  base_ = Read({});
  fingerprint_ = Fingerprint();
}

SweepPoint SweepPlan::Point(int index) const {
  SweepPoint point;
  point.index = index;
  point.seed = SplitMix64::Derive(spec_.seed, static_cast<std::uint64_t>(index));
  const int samples = spec_.samples;
  int grid_index = index / samples;
  std::vector<int> choice(spec_.grid.size());
  for (std::size_t axis = spec_.grid.size(); axis-- > 0;) {
    const int count = static_cast<int>(spec_.grid[axis].yaml.size());
    choice[axis] = grid_index % count;
    grid_index /= count;
  }
  for (std::size_t axis = 0; axis < spec_.grid.size(); ++axis) {
    point.yaml.push_back(spec_.grid[axis].yaml[choice[axis]]);
    point.labels.push_back(spec_.grid[axis].labels[choice[axis]]);
  }
  SplitMix64 random(point.seed);
  for (const SweepSpec::Draw& draw : spec_.draws) {
    const std::string value = NumberText(draw.distribution.Draw(random));
    point.yaml.push_back(value);
    point.labels.push_back(value);
  }
  return point;
}

Scenario SweepPlan::ScenarioOf(const SweepPoint& point) const {
  std::vector<std::pair<std::string, std::string>> values;
  for (std::size_t i = 0; i < keys_.size(); ++i) values.emplace_back(keys_[i], point.yaml[i]);
  Scenario scenario = Read(values);
  scenario.name = base_.name;
  return scenario;
}

Scenario SweepPlan::Read(const std::vector<std::pair<std::string, std::string>>& values) const {
  YamlOverrides overrides(ScenarioReader::Aliases());
  for (const SweepSpec::Assignment& set : spec_.sets) overrides.Add(set.path + "=" + set.yaml);
  for (const auto& [path, yaml] : values) overrides.Add(path + "=" + yaml);
  Scenario scenario = ScenarioReader::ReadText(spec_.base_text, spec_.base_file,
                                               spec_.base_directory, overrides, policy_,
                                               robots_.get());
  if (!unnamed_base_name_.empty()) scenario.name = unnamed_base_name_;
  return scenario;
}

std::uint64_t SweepPlan::Fingerprint() const {
  std::uint64_t hash = Fnv1a(WriteScenarioYaml(base_), 0xCBF29CE484222325ull);
  for (const std::string& key : keys_) hash = Fnv1a(key + '\n', hash);
  for (const SweepSpec::GridAxis& axis : spec_.grid) {
    for (const std::string& value : axis.yaml) hash = Fnv1a(value + '\n', hash);
  }
  for (const SweepSpec::Draw& draw : spec_.draws) {
    hash = Fnv1a(draw.distribution.Text() + '\n', hash);
  }
  return Fnv1a(std::to_string(spec_.samples) + ' ' + std::to_string(spec_.seed), hash);
}

}  // namespace iac
