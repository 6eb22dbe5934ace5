#include "cli/plot_command.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cli/animate_command.h"
#include "cli/gnuplot.h"
#include "cli/sweep_plot.h"
#include "cli/usage_error.h"
#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_node.h"
#include "diagrams/yaml/yaml_overrides.h"

namespace iac::cli {
namespace {

namespace fs = std::filesystem;

/// The number at `path` of DIR/NAME.scenario.yaml (the resolved scenario a run writes),
/// formatted for gnuplot; `fallback` if the file or the value is missing.
std::string ScenarioValue(const fs::path& dir, const std::string& name, const std::string& path,
                          const std::string& fallback) {
  const fs::path file = dir / (name + ".scenario.yaml");
  if (!fs::exists(file)) return fallback;
  try {
    const YAML::Node value = YamlOverrides().Find(YamlNode::ParseFile(file.string()), path);
    return value.IsDefined() && value.IsScalar() ? value.Scalar() : fallback;
  } catch (const InputError& e) {
    std::cerr << "iac plot: " << e.what() << "\n";
    return fallback;
  }
}

/// gnuplot variables for the obstacle circle (fig4's first obstacle) and the release line
/// (fig8's first payload's release time), read from the runs' resolved scenarios; without
/// them the circle has radius 0 and the release line sits at t = -1 (outside the plots).
std::string ObstacleVariables(const fs::path& dir) {
  return "cx=" + ScenarioValue(dir, "fig4", "path.obstacles[0].center[0]", "0") +
         "; cy=" + ScenarioValue(dir, "fig4", "path.obstacles[0].center[1]", "0") +
         "; r=" + ScenarioValue(dir, "fig4", "path.obstacles[0].radius", "0") +
         "; release=" + ScenarioValue(dir, "fig8", "payloads[0].release_time", "-1");
}

/// The header names of a CSV file; empty if it cannot be read.
std::set<std::string> CsvColumns(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, column;
  std::set<std::string> columns;
  if (!std::getline(in, header)) return columns;
  std::istringstream fields(header);
  while (std::getline(fields, column, ',')) columns.insert(column);
  return columns;
}

/// One figure: a gnuplot script drawing `left` and, where any of them exist, `right`
/// (the extended-law twins) as a second panel. Each list is a set of run names.
struct Figure {
  std::string name;     ///< output file stem in DIR/figures/
  std::string script;   ///< file in the plot script folder
  std::string caption;  ///< the figure's title
  std::vector<std::string> left;
  std::vector<std::string> right;
  std::vector<std::string> columns;  ///< CSV columns the script reads
};

const std::vector<Figure>& Figures() {
  const std::vector<std::string> path{"t", "ee_x", "ee_y", "ee_x_des", "ee_y_des"};
  const std::vector<std::string> innovation{"t", "innov_1", "innov_2"};
  const std::vector<std::string> velocity{"t", "ee_vx", "ee_vy", "ee_vx_des", "ee_vy_des"};
  // The ETS-VII runs by law (paper form left, extended right), the ideal in both.
  const std::vector<std::string> ets7_paper{"ets7-ideal", "ets7-payload", "ets7-iac",
                                            "ets7-release"};
  const std::vector<std::string> ets7_extended{"ets7-ideal", "ets7-iac-ext", "ets7-iac-composed",
                                               "ets7-release-iac"};
  const std::vector<std::string> pose{"t",        "ee_x",     "ee_y",    "ee_z",
                                      "ee_x_des", "ee_y_des", "ee_z_des"};
  const std::vector<std::string> attitude{
      "t", "ee_qw", "ee_qx", "ee_qy", "ee_qz", "ee_qw_des", "ee_qx_des", "ee_qy_des", "ee_qz_des"};
  static const std::vector<Figure> figures{
      {"fig2",
       "path.gp",
       "Fig. 2: no payload, parameters known (ideal PD response)",
       {"fig2"},
       {},
       path},
      {"fig3", "path.gp", "Fig. 3: unknown 200 kg payload, no adaptation", {"fig3"}, {}, path},
      {"fig4",
       "path.gp",
       "Fig. 4: unknown 200 kg payload, Integrated Adaptive Control",
       {"fig4"},
       {"fig4-ext"},
       path},
      {"fig4b",
       "path.gp",
       "Fig. 4b: as Fig. 4 from the estimate M = I, b = 0",
       {"fig4b"},
       {"fig4b-ext"},
       path},
      {"fig5",
       "driving.gp",
       "Fig. 5: output-error driving function, no adaptation (fig3)",
       {"fig3"},
       {},
       innovation},
      {"fig6",
       "driving.gp",
       "Fig. 6: output-error driving function, Integrated Adaptive Control",
       {"fig4"},
       {"fig4-ext"},
       innovation},
      {"fig7",
       "path.gp",
       "Fig. 7: 505 kg payload dropped at 0.5 s, no adaptation",
       {"fig7"},
       {"fig7-ext"},
       path},
      {"fig8",
       "path.gp",
       "Fig. 8: payload dropped at 0.5 s, Integrated Adaptive Control",
       {"fig8"},
       {"fig8-ext"},
       path},
      {"fig9",
       "velocity.gp",
       "Fig. 9: end-effector velocity after the payload drop (fig8)",
       {"fig8"},
       {"fig8-ext"},
       velocity},
      {"rho_G",
       "rho.gp",
       "spectral radius of the eq. (51) loop gain G",
       {"fig4", "fig8"},
       {},
       {"t", "rho_G"}},
      {"ets7-error", "error3d.gp", "ETS-VII: tool position error", ets7_paper, ets7_extended, pose},
      {"ets7-position",
       "components.gp",
       "ETS-VII: tool position components, unknown target",
       {"ets7-payload"},
       {"ets7-iac-ext"},
       pose},
      {"ets7-attitude", "attitude.gp", "ETS-VII: tool attitude error", ets7_paper, ets7_extended,
       attitude},
      {"ets7-path",
       "path3d.gp",
       "ETS-VII: the tool's path, two projections",
       {"ets7-ideal", "ets7-payload", "ets7-iac-ext"},
       {"ets7-ideal", "ets7-payload", "ets7-iac-ext", "ets7-iac-composed"},
       pose},
      {"ets7-base",
       "base_attitude.gp",
       "ETS-VII: how far the chaser turns",
       {"ets7-ideal", "ets7-payload", "ets7-iac"},
       ets7_extended,
       {"t", "qw_s"}},
      {"ur5-error",
       "error3d.gp",
       "UR5 mounted on a 500 kg servicer: tool position error",
       {"ur5-servicer-ideal", "ur5-servicer-payload"},
       {"ur5-servicer-ideal", "ur5-servicer-iac", "ur5-servicer-iac-composed"},
       pose},
      {"planar3-error",
       "error.gp",
       "3-link arm (redundant): tracking error",
       {"planar3-ideal", "planar3-payload"},
       {"planar3-ideal", "planar3-iac-ext", "planar3-iac-ext-posture", "planar3-iac-composed"},
       path},
      {"error",
       "error.gp",
       "tracking error of every run",
       {"fig2", "fig3", "fig4", "fig4b", "fig7", "fig8"},
       {"fig2", "fig4-ext", "fig4b-ext", "fig7-ext", "fig8-ext"},
       path},
  };
  return figures;
}

/// The runs of `runs` whose CSV exists in `dir` with every column of `figure`, space-joined;
/// notes each one that is missing on stderr.
std::string AvailableRuns(const fs::path& dir, const Figure& figure,
                          const std::vector<std::string>& runs) {
  std::string available;
  for (const std::string& run : runs) {
    const fs::path csv = dir / (run + ".csv");
    if (!fs::exists(csv)) {
      static std::set<std::string> noted;  // one note per missing CSV
      if (!noted.insert(run).second) continue;
      std::cerr << "iac plot: no " << csv.string() << ", skipping " << run << " (run `iac run "
                << run << " --out " << dir.string() << "`)\n";
      continue;
    }
    const std::set<std::string> columns = CsvColumns(csv);
    std::string missing;
    for (const std::string& column : figure.columns) {
      if (columns.count(column) == 0) missing += " " + column;
    }
    if (!missing.empty()) {
      std::cerr << "iac plot: " << figure.name << ": " << csv.string() << " lacks columns"
                << missing << ", skipping " << run << "\n";
      continue;
    }
    available += (available.empty() ? "" : " ") + run;
  }
  return available;
}

/// The second panel's runs: `right` if it shows any run the first panel does not (the
/// extended-law twins), else none.
std::string SecondPanel(const Figure& figure, const std::string& right) {
  std::istringstream words(right);
  for (std::string word; words >> word;) {
    if (std::find(figure.left.begin(), figure.left.end(), word) == figure.left.end()) return right;
  }
  return "";
}

/// Figs. 2-9 and the others of Figures() from `dir`'s CSVs into `dir`/figures/.
WrittenFiles PlotFigures(const fs::path& dir, const fs::path& scripts) {
  const fs::path figures_dir = dir / "figures";
  fs::create_directories(figures_dir);
  const std::string obstacle = ObstacleVariables(dir);
  WrittenFiles files;
  for (const Figure& figure : Figures()) {
    const std::string left = AvailableRuns(dir, figure, figure.left);
    if (left.empty()) {
      std::cerr << "iac plot: skipping figure " << figure.name << " (none of its runs)\n";
      continue;
    }
    const std::string right = SecondPanel(figure, AvailableRuns(dir, figure, figure.right));
    for (const std::string format : {"png", "svg"}) {
      const fs::path output = figures_dir / (figure.name + "." + format);
      const std::string variables =
          "dir=" + GnuplotString(dir.string()) + "; scripts=" + GnuplotString(scripts.string()) +
          "; output=" + GnuplotString(output.string()) + "; format=" + GnuplotString(format) +
          "; figure=" + GnuplotString(figure.name) + "; caption=" + GnuplotString(figure.caption) +
          "; left=" + GnuplotString(left) + "; right=" + GnuplotString(right) + "; " + obstacle;
      const int status = Spawn({"gnuplot", "-e", variables, (scripts / figure.script).string()});
      if (status == 0 && fs::exists(output)) {
        ++files.written;
      } else {
        std::cerr << "iac plot: gnuplot failed on " << (scripts / figure.script).string() << " for "
                  << output.string() << " (status " << status << ")\n";
        ++files.failed;
      }
    }
  }
  std::cerr << "iac plot: wrote " << files.written << " files to " << figures_dir.string()
            << "/ (scripts from " << scripts.string() << ")\n";
  return files;
}

}  // namespace

int PlotDirectory(const std::string& dir_text, const std::map<std::string, std::string>& packages) {
  const fs::path dir(dir_text);
  if (!fs::is_directory(dir)) {
    throw UsageError("iac plot: '" + dir_text +
                     "' is not a directory (write one with `iac run all --out " + dir_text + "`)");
  }
  if (fs::exists(dir / "sweep.csv")) return PlotSweepDirectory(dir_text);
  const fs::path scripts = PlotScriptDir();
  RequireGnuplot(scripts);
  const WrittenFiles figures = PlotFigures(dir, scripts);
  const WrittenFiles animations = AnimateDirectory(dir_text, packages);
  if (figures.written + animations.written == 0) {
    std::cerr << "iac plot: nothing written: no experiment CSV in '" << dir_text << "'\n";
    return kExitFailure;
  }
  return figures.failed + animations.failed == 0 ? 0 : kExitFailure;
}

Subcommand AddPlotCommand(CLI::App& iac) {
  auto* plot = iac.add_subcommand(
      "plot", "render Figs. 2-9 and animations from DIR/*.csv, or a sweep's figures, into DIR/");
  auto dir = std::make_shared<std::string>();
  auto package_paths = std::make_shared<std::vector<std::string>>();
  plot->add_option("DIR", *dir, "directory written by `iac run --out DIR` or `iac sweep`")
      ->required();
  plot->add_option("--package-path", *package_paths,
                   "NAME=DIR: the folder of the URDF's package://NAME/ meshes (repeatable)");
  return {plot,
          [dir, package_paths] { return PlotDirectory(*dir, ParsePackagePaths(*package_paths)); }};
}

}  // namespace iac::cli
