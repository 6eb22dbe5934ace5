#include "cli/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cli/gnuplot.h"
#include "cli/usage_error.h"
#include "diagrams/sweep/sweep_table.h"
#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_node.h"
#include "diagrams/yaml/yaml_overrides.h"

namespace iac::cli {

namespace {

namespace fs = std::filesystem;

using Row = std::vector<std::string>;

/// DIR/sweep.csv, read whole (a few hundred bytes per run).
struct SweepCsv {
  Row header;
  std::vector<Row> rows;
  std::size_t first_key = 2, end_keys = 2;  // the dispersed keys' columns

  std::size_t Column(const std::string& name) const {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  }
};

SweepCsv ReadSweepCsv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  const auto header = std::getline(in, line) ? SweepTable::Split(line) : std::nullopt;
  const std::size_t results = SweepTable::ResultColumns().size();
  if (!header || header->size() < 2 + results || (*header)[0] != "index") {
    throw std::runtime_error("iac plot: '" + file.string() + "' is not a sweep table");
  }
  SweepCsv csv;
  csv.header = *header;
  csv.end_keys = header->size() - results;
  for (int number = 2; std::getline(in, line); ++number) {
    auto fields = SweepTable::Split(line);
    if (!fields || fields->size() != header->size()) {
      throw std::runtime_error("iac plot: " + file.string() + ":" + std::to_string(number) +
                               ": not a row of the table");
    }
    csv.rows.push_back(std::move(*fields));
  }
  return csv;
}

/// The number `text` spells, entirely; nullopt for anything else (a word, `nan`, empty).
std::optional<double> Number(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::set<std::string> Distinct(const SweepCsv& csv, std::size_t column) {
  std::set<std::string> values;
  for (const Row& row : csv.rows) values.insert(row[column]);
  return values;
}

bool NumericColumn(const SweepCsv& csv, std::size_t column) {
  return std::all_of(csv.rows.begin(), csv.rows.end(),
                     [column](const Row& row) { return Number(row[column]).has_value(); });
}

/// What the figures show: the axes' keys and the keys whose combinations make the curves
/// (those with at most 12 values; keys with more, random draws, are left to scatter).
struct Layout {
  std::size_t x = 0;
  std::optional<std::size_t> y;  // the map's second key
  bool categorical = false;      // x is not numeric: its values in order of appearance
  bool scatter = false;          // a key varies freely along the curves: points only
  std::vector<std::size_t> groups;
};

Layout ChooseLayout(const SweepCsv& csv) {
  Layout layout;
  std::vector<std::size_t> numeric;
  for (std::size_t c = csv.first_key; c < csv.end_keys; ++c) {
    if (NumericColumn(csv, c) && Distinct(csv, c).size() >= 2) numeric.push_back(c);
  }
  layout.categorical = numeric.empty();
  layout.x = layout.categorical ? csv.first_key : numeric[0];
  if (numeric.size() >= 2) layout.y = numeric[1];
  for (std::size_t c = csv.first_key; c < csv.end_keys; ++c) {
    if (c == layout.x) continue;
    const bool few = Distinct(csv, c).size() <= 12;
    if (few) layout.groups.push_back(c);
    layout.scatter = layout.scatter || !few;
  }
  return layout;
}

/// A curve: its title and its runs.
struct Curve {
  std::string title;
  std::vector<const Row*> rows;
};

/// The runs that have figures, grouped by the values of `columns` in order of appearance.
std::vector<Curve> Curves(const SweepCsv& csv, const std::vector<std::size_t>& columns) {
  std::vector<Curve> curves;
  const std::size_t status = csv.Column("status");
  for (const Row& row : csv.rows) {
    if (row[status] == "failed") continue;
    std::string title;
    for (const std::size_t c : columns) {
      title += (title.empty() ? "" : ", ") + csv.header[c] + " = " + row[c];
    }
    if (title.empty()) title = "every run";
    auto curve = std::find_if(curves.begin(), curves.end(),
                              [&title](const Curve& c) { return c.title == title; });
    if (curve == curves.end()) curve = curves.insert(curves.end(), Curve{title, {}});
    curve->rows.push_back(&row);
  }
  return curves;
}

/// A string for a whitespace-separated gnuplot data file.
std::string Quoted(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? '\'' : c;
  return quoted + "\"";
}

/// Writes one data file per curve, PREFIX-K.dat (K from 1), sorted by x:
///   x [y] rms_error_m end_time_s diverged label    (header line; label's header: the title)
/// Returns the number of files.
int WriteCurves(const SweepCsv& csv, const Layout& layout, const fs::path& folder,
                const std::string& prefix, bool with_y) {
  std::vector<std::string> categories;  // x's values in order of appearance
  for (const Row& row : csv.rows) {
    if (std::find(categories.begin(), categories.end(), row[layout.x]) == categories.end()) {
      categories.push_back(row[layout.x]);
    }
  }
  const auto x_of = [&](const Row& row) {
    if (!layout.categorical) return *Number(row[layout.x]);
    return static_cast<double>(std::find(categories.begin(), categories.end(), row[layout.x]) -
                               categories.begin());
  };
  const std::size_t rms = csv.Column("rms_error_m"), end = csv.Column("end_time_s");
  const std::size_t status = csv.Column("status");
  std::vector<Curve> curves = Curves(csv, layout.groups);
  if (with_y) {
    std::vector<std::size_t> others;
    for (const std::size_t c : layout.groups) {
      if (c != *layout.y) others.push_back(c);
    }
    curves = Curves(csv, others);
  }
  int count = 0;
  for (Curve& curve : curves) {
    std::stable_sort(curve.rows.begin(), curve.rows.end(),
                     [&](const Row* a, const Row* b) { return x_of(*a) < x_of(*b); });
    std::ofstream out(folder / (prefix + "-" + std::to_string(++count) + ".dat"));
    out << (with_y ? "x y" : "x") << " rms_error_m end_time_s diverged " << Quoted(curve.title)
        << "\n";
    for (const Row* row : curve.rows) {
      out << x_of(*row) << " ";
      if (with_y) out << (*row)[*layout.y] << " ";
      out << (*row)[rms] << " " << (*row)[end] << " " << ((*row)[status] == "diverged" ? 1 : 0)
          << " " << Quoted((*row)[layout.x]) << "\n";
    }
    if (!out) throw std::runtime_error("iac plot: cannot write into '" + folder.string() + "'");
  }
  return count;
}

/// A number of the resolved base scenario DIR/base.scenario.yaml, as text; `fallback` if
/// it is missing.
std::string BaseValue(const fs::path& dir, const std::string& path, const std::string& fallback) {
  try {
    const YAML::Node value =
        YamlOverrides().Find(YamlNode::ParseFile((dir / "base.scenario.yaml").string()), path);
    return value.IsDefined() && value.IsScalar() ? value.Scalar() : fallback;
  } catch (const InputError&) {
    return fallback;
  }
}

/// Runs `script` for PNG and SVG into figures/STEM.*; returns the files written.
int Render(const fs::path& scripts, const std::string& script, const std::string& variables,
           const fs::path& figures, const std::string& stem) {
  int written = 0;
  for (const std::string format : {"png", "svg"}) {
    const fs::path output = figures / (stem + "." + format);
    const std::string all = variables + "; output=" + GnuplotString(output.string()) +
                            "; format=" + GnuplotString(format);
    const int status = Spawn({"gnuplot", "-e", all, (scripts / script).string()});
    if (status == 0 && fs::exists(output)) {
      ++written;
    } else {
      std::cerr << "iac plot: gnuplot failed on " << (scripts / script).string() << " for "
                << output.string() << " (status " << status << ")\n";
    }
  }
  return written;
}

}  // namespace

int PlotSweepDirectory(const std::string& dir_text) {
  const fs::path dir(dir_text);
  const SweepCsv csv = ReadSweepCsv(dir / "sweep.csv");
  if (csv.rows.empty() || csv.first_key == csv.end_keys) {
    throw std::runtime_error("iac plot: '" + (dir / "sweep.csv").string() + "' has no runs");
  }
  const fs::path scripts = PlotScriptDir();
  RequireGnuplot(scripts);
  const fs::path figures = dir / "figures", data = figures / "sweep-data";
  fs::create_directories(data);
  const Layout layout = ChooseLayout(csv);
  const std::size_t failed = std::count_if(csv.rows.begin(), csv.rows.end(), [&](const Row& r) {
    return r[csv.Column("status")] == "failed";
  });
  if (failed > 0) std::cerr << "iac plot: leaving out " << failed << " failed runs\n";

  const std::string base = BaseValue(dir, "name", "the base scenario");
  const std::string common = "data=" + GnuplotString(data.string()) +
                             "; xlabel=" + GnuplotString(csv.header[layout.x]) +
                             "; duration=" + BaseValue(dir, "duration", "0");
  const int curves = WriteCurves(csv, layout, data, "line", false);
  int written = Render(scripts, "sweep.gp",
                       common + "; n=" + std::to_string(curves) +
                           "; style=" + GnuplotString(layout.scatter ? "points" : "linespoints") +
                           "; categorical=" + (layout.categorical ? "1" : "0") + "; caption=" +
                           GnuplotString("sweep of " + base + ": tracking error and divergence"),
                       figures, "sweep");
  if (layout.y) {
    const int maps = WriteCurves(csv, layout, data, "map", true);
    written += Render(scripts, "sweep_map.gp",
                      common + "; n=" + std::to_string(maps) +
                          "; ylabel=" + GnuplotString(csv.header[*layout.y]) +
                          "; caption=" + GnuplotString("sweep of " + base + ": RMS tracking error"),
                      figures, "sweep-map");
  }
  std::cerr << "iac plot: wrote " << written << " files to " << figures.string() << "/\n";
  return written > 0 && written == (layout.y ? 4 : 2) ? 0 : kExitFailure;
}

}  // namespace iac::cli
