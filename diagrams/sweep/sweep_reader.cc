#include "diagrams/sweep/sweep_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/scenario/scenario_writer.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_overrides.h"
#include "framework/number_text.h"

namespace iac {

namespace fs = std::filesystem;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A value as YAML text that YamlOverrides reads back as the same value.
std::string FlowText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

/// A value as the table writes it: a scalar's own text, anything else in flow style.
std::string Label(const YAML::Node& node) {
  return node.IsScalar() ? node.Scalar() : FlowText(node);
}

/// A scenario reader's error without the "--set" of the values that came from the sweep.
std::string Describe(const InputError& error) {
  if (error.file() != YamlNode::kUnpositionedSource) return error.what();
  return (error.key_path().empty() ? "" : error.key_path() + ": ") + error.message();
}

/// Whether key path `path` is `prefix` or lies beneath it (`prefix.` or `prefix[`).
bool Beneath(const std::string& path, const std::string& prefix) {
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

/// The whole of a file; nullopt if it cannot be read.
std::optional<std::string> FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf())) return std::nullopt;
  return text.str();
}

/// Seeds are 64-bit: YamlNode::Integer stops at int.
std::uint64_t ReadSeed(const YamlNode& node) {
  const std::string text = node.String();
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, seed);
  if (text.empty() || error != std::errc() || stop != end) {
    throw node.Error("expected an integer from 0 to 18446744073709551615, got '" + text + "'");
  }
  return seed;
}

}  // namespace

SweepPlan SweepReader::ReadFile(const std::string& path, const PathPolicy& policy) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw InputError(path, 0, 0, "", "cannot read the file: it is a directory");
  }
  const std::optional<std::string> text = FileText(path);
  if (!text) {
    throw InputError(path, 0, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
  }
  const fs::path folder = fs::path(path).parent_path();
  return ReadText(*text, path, folder.empty() ? "." : folder.string(), policy);
}

SweepPlan SweepReader::ReadText(const std::string& text, const std::string& source,
                                const std::string& directory, const PathPolicy& policy,
                                long long max_runs) {
  if (max_runs < 1 || max_runs > kMaxRuns) {
    throw std::invalid_argument("SweepReader: max_runs must be in [1, " + std::to_string(kMaxRuns) +
                                "], not " + std::to_string(max_runs));
  }
  const YAML::Node tree = YamlNode::ParseText(text, source);
  SweepReader reader(directory, policy, max_runs);
  return reader.Read(YamlNode(tree, source), source);
}

SweepPlan SweepReader::Read(const YamlNode& node, const std::string& source) {
  const YamlNode root =
      node.Map({"name", "description", "base", "set", "grid", "random", "retention"});
  spec_.file = source;
  spec_.name = fs::path(source).stem().string();
  if (const auto name = root.Optional("name")) spec_.name = name->String();
  ReadBase(root.Required("base"));
  if (const auto sets = root.Optional("set")) ReadSets(*sets);
  const auto grid = root.Optional("grid");
  const auto random = root.Optional("random");
  if (!grid && !random) throw root.Error("a sweep needs a grid, random draws or both");
  if (grid) ReadGrid(*grid);
  if (random) ReadRandom(*random);
  if (const auto retention = root.Optional("retention")) {
    using Retention = SweepSpec::Retention;
    spec_.retention = retention->Choice<Retention>(
        {{"none", Retention::kNone}, {"failed", Retention::kFailed}, {"all", Retention::kAll}});
  }
  CheckRunCount(root);

  try {  // where an index into a list the base leaves at its default starts from
    defaults_ = YAML::Load(WriteScenarioYaml(ScenarioReader::ReadText(
        spec_.base_text, spec_.base_file, spec_.base_directory, YamlOverrides(), policy_)));
  } catch (const std::exception&) {
    defaults_ = YAML::Node(YAML::NodeType::Undefined);  // as ScenarioReader does
  }
  for (std::size_t i = 0; i < sets_.size(); ++i) CheckKey(sets_[i], spec_.sets[i].yaml, i);
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    CheckKey(grid_[i], spec_.grid[i].yaml[0], sets_.size());
  }
  for (std::size_t i = 0; i < draws_.size(); ++i) {
    CheckKey(draws_[i], NumberText(spec_.draws[i].distribution.Landmarks()[0]), sets_.size());
  }
  const SweepPlan plan = CheckSets();
  CheckEveryValue(plan);
  CheckEveryRun(plan, grid ? *grid : *random);
  return plan;
}

/// `base`: a shipped scenario's name, or a file relative to the sweep file (inside its
/// folder unless the policy allows any path).
void SweepReader::ReadBase(const YamlNode& node) {
  const std::string name = node.String();
  const fs::path given(name);
  const bool is_path = name.find('/') != std::string::npos || given.extension() == ".yaml" ||
                       given.extension() == ".yml";
  if (is_path) {
    const fs::path file = given.is_absolute() ? given : fs::path(directory_) / given;
    bool inside = false;
    try {
      inside = !given.is_absolute() &&
               IsInside(ResolvedPath(directory_, name), ResolvedPath(file, name));
    } catch (const std::invalid_argument& e) {
      throw node.Error(e.what());
    }
    if (!policy_.allow_any_path && !inside) {
      throw node.Error("'" + name + "' is outside the sweep file's folder '" + directory_ +
                       "' (sweep files may only read files in their own folder; pass "
                       "--allow-any-path to allow it)");
    }
    spec_.base_file = file.lexically_normal().string();
  } else {
    try {
      spec_.base_file = ScenarioFile(name);
    } catch (const std::invalid_argument& e) {
      throw node.Error(e.what());
    }
  }
  const std::optional<std::string> text = FileText(spec_.base_file);
  if (!text) throw node.Error("cannot read the scenario file '" + spec_.base_file + "'");
  spec_.base_text = *text;
  const fs::path folder = fs::path(spec_.base_file).parent_path();
  spec_.base_directory = folder.empty() ? "." : folder.string();
}

void SweepReader::ReadSets(const YamlNode& node) {
  for (Entry& entry : Entries(node)) {
    spec_.sets.push_back({entry.path, FlowText(entry.value.yaml())});
    sets_.push_back(std::move(entry));
  }
}

void SweepReader::ReadGrid(const YamlNode& node) {
  std::vector<Entry> entries = Entries(node);
  if (entries.empty()) throw node.Error("expected at least one key path with its values");
  for (Entry& entry : entries) {
    SweepSpec::GridAxis axis;
    axis.path = entry.path;
    for (const YamlNode& item : entry.value.Items(1)) {
      axis.yaml.push_back(FlowText(item.yaml()));
      axis.labels.push_back(Label(item.yaml()));
    }
    spec_.grid.push_back(std::move(axis));
    grid_.push_back(std::move(entry));
  }
}

void SweepReader::ReadRandom(const YamlNode& node) {
  const YamlNode random = node.Map({"samples", "seed", "draws"});
  spec_.samples = random.Required("samples").Integer(Bounds::AtLeast(1));
  if (const auto seed = random.Optional("seed")) spec_.seed = ReadSeed(*seed);
  const auto draws = random.Optional("draws");
  if (!draws) return;  // repetitions of the grid's runs
  for (Entry& entry : Entries(*draws)) {
    spec_.draws.push_back({entry.path, ReadDistribution(entry.value)});
    draws_.push_back(std::move(entry));
  }
}

SweepDistribution SweepReader::ReadDistribution(const YamlNode& node) const {
  const YamlNode map = node.Map({"uniform", "normal", "log_uniform"});
  if (map.yaml().size() != 1) {
    throw node.Error("expected exactly one of uniform, normal or log_uniform");
  }
  if (const auto normal = map.Optional("normal")) {
    const YamlNode n = normal->Map({"mean", "sd", "min", "max"});
    const double mean = n.Required("mean").Number();
    const double sd = n.Required("sd").Number(Bounds::Above(0));
    const auto min = n.Optional("min"), max = n.Optional("max");
    const SweepDistribution d = SweepDistribution::Normal(
        mean, sd, min ? min->Number() : -kInfinity, max ? max->Number() : kInfinity);
    if (!(d.lowest() < d.highest())) throw normal->Error("expected min < max");
    if (!(d.truncated_mass() >= 1e-12)) {
      throw normal->Error("min and max leave almost no probability (" +
                          NumberText(d.truncated_mass()) + ") to " + d.Text());
    }
    return d;
  }
  const bool uniform = map.Optional("uniform").has_value();
  const YamlNode range = map.Required(uniform ? "uniform" : "log_uniform");
  const Eigen::VectorXd ends = range.Vector(2, uniform ? Bounds() : Bounds::Above(0));
  if (!(ends[0] < ends[1])) {
    throw range.Error("expected [low, high] with low < high, got [" + NumberText(ends[0]) + ", " +
                      NumberText(ends[1]) + "]");
  }
  return uniform ? SweepDistribution::Uniform(ends[0], ends[1])
                 : SweepDistribution::LogUniform(ends[0], ends[1]);
}

/// The keys of a map of key paths with their values and positions; a key dispersed (or set)
/// twice, also under an old flat name, is an error at its second appearance.
std::vector<SweepReader::Entry> SweepReader::Entries(const YamlNode& map) const {
  const YamlOverrides aliases(ScenarioReader::Aliases());
  std::vector<Entry> entries;
  const std::vector<std::pair<std::string, YamlNode>> values = map.Entries();
  auto key = map.yaml().begin();
  for (const auto& [path, value] : values) {
    const YAML::Mark mark = (key++)->first.Mark();
    Entry entry{path, aliases.Resolve(path), mark.line + 1, mark.column + 1, value};
    const std::vector<Entry>* lists[] = {&sets_, &grid_, &draws_, &entries};
    for (const std::vector<Entry>* others : lists) {
      for (const Entry& other : *others) {
        if (other.resolved != entry.resolved) continue;
        throw KeyError(entry, "'" + path + "' is " + (others == &sets_ ? "set" : "dispersed") +
                                  " already at " + std::to_string(other.line) + ":" +
                                  std::to_string(other.column) + " (as '" + other.path + "')");
      }
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

InputError SweepReader::KeyError(const Entry& entry, const std::string& message) const {
  return InputError(spec_.file, entry.line, entry.column, entry.value.path(), message);
}

void SweepReader::CheckRunCount(const YamlNode& root) const {
  long long runs = spec_.samples;
  for (const SweepSpec::GridAxis& axis : spec_.grid) {
    runs *= static_cast<long long>(axis.yaml.size());
    if (runs > max_runs_) break;
  }
  if (runs > max_runs_) {
    throw root.Error("the sweep has more than " + std::to_string(max_runs_) +
                     " runs; split it into several sweeps");
  }
}

/// That the key path exists in the base scenario (after the first `sets_before` sets): an
/// unknown path, an index past a list's end or into a value that is no list, at the key.
void SweepReader::CheckKey(const Entry& entry, const std::string& yaml,
                           std::size_t sets_before) const {
  YamlOverrides overrides(ScenarioReader::Aliases());
  for (std::size_t i = 0; i < sets_before; ++i) {
    overrides.Add(spec_.sets[i].path + "=" + spec_.sets[i].yaml);
  }
  try {
    overrides.Add(entry.path + "=" + yaml);
  } catch (const InputError&) {
    throw KeyError(entry,
                   "expected a key path like controller.gains.kp[1], got '" + entry.path + "'");
  }
  try {
    YAML::Node tree = YamlNode::ParseText(spec_.base_text, spec_.base_file);
    overrides.ApplyTo(tree, defaults_);
  } catch (const InputError& e) {
    throw KeyError(entry, Describe(e));
  }
}

/// The base scenario with the `set` values; a value it rejects is reported at that value.
SweepPlan SweepReader::CheckSets() const {
  try {
    return SweepPlan(spec_, policy_);
  } catch (const InputError& e) {
    for (const Entry& entry : sets_) {
      if (e.file() == YamlNode::kUnpositionedSource && Beneath(e.key_path(), entry.resolved)) {
        throw Misfit(e, entry, entry.value,
                     entry.value.yaml().IsScalar() ? entry.value.yaml().Scalar()
                                                   : FlowText(entry.value.yaml()));
      }
    }
    throw;
  }
}

/// The error of a value that the base scenario rejects: at the key if the scenario has no
/// such key, else at the value (`at`).
InputError SweepReader::Misfit(const InputError& error, const Entry& entry, const YamlNode& at,
                               const std::string& label) const {
  const bool unknown_key =
      error.message().rfind("unknown key", 0) == 0 && Beneath(entry.resolved, error.key_path());
  if (unknown_key) return KeyError(entry, Describe(error));
  const bool about_it =
      error.file() == YamlNode::kUnpositionedSource && Beneath(error.key_path(), entry.resolved);
  const std::string message =
      about_it ? Describe(error) : "with " + entry.path + " = " + label + ": " + Describe(error);
  return InputError(spec_.file, at.line(), at.column(), at.path(), message);
}

void SweepReader::CheckValue(const SweepPlan& plan, const Entry& entry, const YamlNode& at,
                             const std::string& yaml, const std::string& label) const {
  try {
    plan.Read({{entry.path, yaml}});
  } catch (const InputError& e) {
    throw Misfit(e, entry, at, label);
  }
}

/// Every grid value, and the ends (and mean) of every distribution, on the base scenario.
void SweepReader::CheckEveryValue(const SweepPlan& plan) const {
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    const std::vector<YamlNode> items = grid_[i].value.Items();
    for (std::size_t j = 0; j < items.size(); ++j) {
      CheckValue(plan, grid_[i], items[j], spec_.grid[i].yaml[j], spec_.grid[i].labels[j]);
    }
  }
  for (std::size_t i = 0; i < draws_.size(); ++i) {
    for (const double value : spec_.draws[i].distribution.Landmarks()) {
      CheckValue(plan, draws_[i], draws_[i].value, NumberText(value),
                 NumberText(value) + " (from " + spec_.draws[i].distribution.Text() + ")");
    }
  }
}

/// Every run's scenario, read once: valid values may still not fit together.
void SweepReader::CheckEveryRun(const SweepPlan& plan, const YamlNode& at) const {
  for (int index = 0; index < plan.size(); ++index) {
    const SweepPoint point = plan.Point(index);
    try {
      plan.ScenarioOf(point);
    } catch (const InputError& e) {
      std::string values;
      for (std::size_t i = 0; i < plan.keys().size(); ++i) {
        values += (i == 0 ? "" : ", ") + plan.keys()[i] + " = " + point.labels[i];
      }
      throw at.Error("run " + std::to_string(index) + " (" + values + "): " + Describe(e));
    }
  }
}

}  // namespace iac
