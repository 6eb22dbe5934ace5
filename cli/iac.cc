// The `iac` command line: lists, runs, exports and plots the paper's Section VI experiments.
//
//   iac list                                   one line per experiment
//   iac keys [NAME]                            every --set key with its value (default or NAME's)
//   iac run NAME... | all [--out DIR] [--set key=value]...
//                                              writes DIR/NAME.csv and DIR/NAME.summary.json
//   iac dot NAME [--set key=value]...          the experiment's block graph as Graphviz DOT
//   iac plot DIR                               Figs. 2-9 from DIR/*.csv into DIR/figures/
//   iac robot NAME|FILE.urdf [--end-effector LINK] [--task KIND] [--q VALUES]
//                                              a robot model's summary (plant/robot_report.h)
//
// Exit codes: 0 success, 1 a run or a tool failed, 2 bad command line (unknown experiment,
// unknown --set key or bad value). Diverged runs are results, not failures: they exit 0.

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "diagrams/experiment_catalog.h"
#include "diagrams/experiment_config.h"
#include "diagrams/experiment_diagram.h"
#include "diagrams/experiment_runner.h"
#include "diagrams/paper_path.h"
#include "framework/dot_export.h"
#include "plant/robot_report.h"
#include "plant/shipped_robots.h"
#include "plant/urdf_loader.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/// A command-line mistake (unknown experiment, key or value): exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The names of `names`, with "all" expanded to every experiment in catalog order.
std::vector<std::string> ExpandNames(const std::vector<std::string>& names) {
  std::vector<std::string> expanded;
  for (const std::string& name : names) {
    if (name == "all") {
      for (const auto& config : iac::PaperExperiments()) expanded.push_back(config.name);
    } else {
      expanded.push_back(name);
    }
  }
  return expanded;
}

/// The catalog's experiment `name` with every "key=value" of `sets` applied and validated.
iac::ExperimentConfig Configure(const std::string& name, const std::vector<std::string>& sets) {
  iac::ExperimentConfig config;
  try {
    config = iac::FindExperiment(name);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  for (const std::string& set : sets) {
    const auto equals = set.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw UsageError("--set '" + set + "': expected key=value (see `iac keys`)");
    }
    try {
      config.Set(set.substr(0, equals), set.substr(equals + 1));
    } catch (const std::exception& e) {
      throw UsageError(e.what());
    }
  }
  try {
    config.Validate();
  } catch (const std::exception& e) {
    throw UsageError(name + ": " + e.what());
  }
  return config;
}

int List() {
  std::size_t width = 0;
  for (const auto& config : iac::PaperExperiments()) width = std::max(width, config.name.size());
  for (const auto& config : iac::PaperExperiments()) {
    std::cout << std::left << std::setw(static_cast<int>(width) + 2) << config.name
              << config.description << "\n";
  }
  return 0;
}

int Keys(const std::string& name) {
  const iac::ExperimentConfig config = name.empty() ? iac::ExperimentConfig{} : Configure(name, {});
  std::size_t width = 0, value_width = 0;
  for (const auto& [key, description] : iac::ExperimentConfig::Keys()) {
    width = std::max(width, key.size());
    value_width = std::max(value_width, config.Get(key).size());
  }
  std::cout << "--set keys and their " << (name.empty() ? "defaults" : "values in " + name)
            << ":\n";
  for (const auto& [key, description] : iac::ExperimentConfig::Keys()) {
    std::cout << "  " << std::left << std::setw(static_cast<int>(width) + 2) << key
              << std::setw(static_cast<int>(value_width) + 2) << config.Get(key) << description
              << "\n";
  }
  return 0;
}

/// One line of figures of merit for a finished run (errors in m, torque in N m).
void PrintSummary(const iac::ExperimentRun& run) {
  const iac::RunSummary& s = run.summary;
  std::ostringstream line;
  line << std::setprecision(4) << run.config.name << ": rms " << s.rms_error_m << " m, max "
       << s.max_error_m << " m, final " << s.final_error_m << " m, clearance "
       << s.obstacle_clearance_m << " m, peak torque " << s.peak_torque_Nm << " N m, ";
  if (s.diverged) {
    line << "diverged at " << s.diverged_at_s << " s (" << s.stop_reason << ")";
  } else {
    line << "not diverged";
  }
  line << ", " << s.steps << " steps, " << s.wall_time_s << " s wall";
  std::cout << line.str() << std::endl;
}

int Run(const std::vector<std::string>& names, const std::string& out_dir,
        const std::vector<std::string>& sets) {
  // Configure everything first, so a typo fails before minutes of simulation.
  std::vector<iac::ExperimentConfig> configs;
  for (const std::string& name : ExpandNames(names)) configs.push_back(Configure(name, sets));

  const bool tty = isatty(fileno(stderr)) != 0;
  int failures = 0;
  for (const iac::ExperimentConfig& config : configs) {
    const auto progress = [&](double t) {
      std::cerr << config.name << ": t = " << t << " / " << config.t_end << " s"
                << (tty ? "\r" : "\n") << std::flush;
    };
    try {
      const iac::ExperimentRun run = iac::RunExperiment(config, out_dir, progress);
      if (tty) std::cerr << std::string(40, ' ') << "\r" << std::flush;
      PrintSummary(run);
    } catch (const std::exception& e) {
      std::cerr << "iac run: " << config.name << " failed: " << e.what() << "\n";
      ++failures;
    }
  }
  if (!out_dir.empty() && failures < static_cast<int>(configs.size())) {
    std::cerr << "results in " << out_dir << "/ (plot them with `iac plot " << out_dir << "`)\n";
  }
  return failures == 0 ? 0 : kExitFailure;
}

int Dot(const std::string& name, const std::vector<std::string>& sets) {
  const iac::ExperimentDiagram experiment(Configure(name, sets));
  std::cout << iac::ToDot(experiment.diagram());
  return 0;
}

// ---- robot --------------------------------------------------------------------------------

/// Numbers separated by commas or spaces, e.g. "0, 2.0944".
Eigen::VectorXd ParseNumbers(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::string field;
  std::istringstream fields(text);
  while (fields >> field) {
    std::istringstream parts(field);
    for (std::string part; std::getline(parts, part, ',');) {
      if (part.empty()) continue;
      char* end = nullptr;
      const double value = std::strtod(part.c_str(), &end);
      if (end == part.c_str() || *end != '\0' || !std::isfinite(value)) {
        throw UsageError(option + ": expected numbers, got '" + part + "'");
      }
      values.push_back(value);
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

iac::TaskKind ParseTaskKind(const std::string& text) {
  for (iac::TaskKind kind :
       {iac::TaskKind::kPlanarPosition, iac::TaskKind::kPosition, iac::TaskKind::kPose}) {
    if (text == iac::TaskKindName(kind)) return kind;
  }
  throw UsageError("--task: expected planar_position, position or pose, got '" + text + "'");
}

/// `iac robot`: load, validate, summarize. A bad file is a usage error (exit 2).
int Robot(const std::string& name, const std::string& end_effector, const std::string& task,
          const std::string& joints) {
  try {
    iac::UrdfOptions options;
    options.end_effector = end_effector;
    iac::RobotSetup setup{iac::LoadUrdfFile(iac::RobotFile(name), options), {}, {}};
    const bool planar = setup.robot.base_kind() == iac::BaseKind::kPlanar;
    setup.task.kind = task.empty()
                          ? (planar ? iac::TaskKind::kPlanarPosition : iac::TaskKind::kPose)
                          : ParseTaskKind(task);
    Eigen::VectorXd q0 = setup.robot.DefaultQ();
    if (!joints.empty()) {
      const Eigen::VectorXd q_m = ParseNumbers("--q", joints);
      if (q_m.size() != setup.robot.num_joints()) {
        throw UsageError("--q: expected " + std::to_string(setup.robot.num_joints()) +
                         " joint values, got " + std::to_string(q_m.size()));
      }
      q0.tail(q_m.size()) = q_m;
    }
    std::cout << "robot " << iac::RobotFile(name) << "\n";
    iac::WriteRobotReport(setup, q0, std::cout);
  } catch (const iac::RobotModelError& e) {
    throw UsageError(e.what());
  }
  return 0;
}

// ---- plot ---------------------------------------------------------------------------------

/// Runs `argv` (searched on PATH) and returns its exit status; -1 if it could not start.
int Spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The folder of the gnuplot scripts: $IAC_PLOT_DIR, else the installed copy next to this
/// program (<prefix>/share/iac/plot), else the source tree's scripts/plot.
fs::path PlotScriptDir() {
  if (const char* env = std::getenv("IAC_PLOT_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "iac" / "plot";
    if (fs::exists(installed / "common.gp", error)) return installed;
  }
  return IAC_PLOT_DIR;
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

/// A string literal for gnuplot's -e (single-quoted; single quotes are doubled).
std::string GnuplotString(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'') ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

int Plot(const std::string& dir_text) {
  const fs::path dir(dir_text);
  if (!fs::is_directory(dir)) {
    throw UsageError("iac plot: '" + dir_text +
                     "' is not a directory (write one with `iac run all --out " + dir_text + "`)");
  }
  const fs::path scripts = PlotScriptDir();
  if (!fs::exists(scripts / "common.gp")) {
    throw std::runtime_error("iac plot: no gnuplot scripts in '" + scripts.string() +
                             "' (set IAC_PLOT_DIR to the folder holding common.gp)");
  }
  if (Spawn({"gnuplot", "-e", "set terminal pngcairo; set terminal svg"}) != 0) {
    throw std::runtime_error(
        "iac plot: needs gnuplot with the pngcairo and svg terminals (Debian: gnuplot-nox); "
        "check with `gnuplot -e \"set terminal\"`");
  }
  const fs::path figures_dir = dir / "figures";
  fs::create_directories(figures_dir);

  const Eigen::Vector2d center = iac::PaperPath::ObstacleCenter();
  std::ostringstream obstacle;
  obstacle << std::setprecision(17) << "cx=" << center.x() << "; cy=" << center.y()
           << "; r=" << iac::PaperPath::kObstacleRadius
           << "; release=" << iac::FindExperiment("fig8").release_time;

  int written = 0, failed = 0;
  for (const Figure& figure : Figures()) {
    const std::string left = AvailableRuns(dir, figure, figure.left);
    if (left.empty()) {
      std::cerr << "iac plot: skipping figure " << figure.name << " (none of its runs)\n";
      continue;
    }
    std::string right = AvailableRuns(dir, figure, figure.right);
    // A second panel only for runs the first does not show (e.g. no -ext run written).
    bool new_run = false;
    std::istringstream words(right);
    for (std::string word; words >> word;) {
      new_run =
          new_run || std::find(figure.left.begin(), figure.left.end(), word) == figure.left.end();
    }
    if (!new_run) right.clear();
    for (const std::string format : {"png", "svg"}) {
      const fs::path output = figures_dir / (figure.name + "." + format);
      const std::string variables =
          "dir=" + GnuplotString(dir.string()) + "; scripts=" + GnuplotString(scripts.string()) +
          "; output=" + GnuplotString(output.string()) + "; format=" + GnuplotString(format) +
          "; figure=" + GnuplotString(figure.name) + "; caption=" + GnuplotString(figure.caption) +
          "; left=" + GnuplotString(left) + "; right=" + GnuplotString(right) + "; " +
          obstacle.str();
      const int status = Spawn({"gnuplot", "-e", variables, (scripts / figure.script).string()});
      if (status == 0 && fs::exists(output)) {
        ++written;
      } else {
        std::cerr << "iac plot: gnuplot failed on " << (scripts / figure.script).string() << " for "
                  << output.string() << " (status " << status << ")\n";
        ++failed;
      }
    }
  }
  std::cerr << "iac plot: wrote " << written << " files to " << figures_dir.string()
            << "/ (scripts from " << scripts.string() << ")\n";
  if (written == 0) {
    std::cerr << "iac plot: no figure written: no experiment CSV in '" << dir_text << "'\n";
    return kExitFailure;
  }
  return failed == 0 ? 0 : kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "iac: the experiments of \"Integrated Adaptive Control of Space Manipulators\" "
      "(Sec. VI) as block diagrams"};
  app.require_subcommand(1);

  app.add_subcommand("list", "one line per experiment");

  auto* keys = app.add_subcommand("keys", "every --set key with its default (or NAME's) value");
  std::string keys_name;
  keys->add_option("NAME", keys_name, "show the values of this experiment");

  auto* run = app.add_subcommand("run", "run experiments, write DIR/NAME.csv and .summary.json");
  std::vector<std::string> run_names, run_sets;
  std::string out_dir = "out";
  bool help_keys = false;
  run->add_option("NAME", run_names, "experiments (see `iac list`), or all");
  run->add_option("--out", out_dir, "output directory")->capture_default_str();
  run->add_option("--set", run_sets, "override a parameter, key=value (see `iac keys`)");
  run->add_flag("--help-keys", help_keys, "list the --set keys with their defaults");

  auto* dot = app.add_subcommand("dot", "print an experiment's block graph as Graphviz DOT");
  std::string dot_name;
  std::vector<std::string> dot_sets;
  dot->add_option("NAME", dot_name, "experiment (see `iac list`)")->required();
  dot->add_option("--set", dot_sets, "override a parameter, key=value (see `iac keys`)");

  auto* plot = app.add_subcommand("plot", "render Figs. 2-9 from DIR/*.csv into DIR/figures/");
  std::string plot_dir;
  plot->add_option("DIR", plot_dir, "directory written by `iac run --out DIR`")->required();

  auto* robot = app.add_subcommand("robot", "summarize a robot model (URDF) before flying it");
  std::string robot_name, robot_end_effector, robot_task, robot_q;
  robot->add_option("ROBOT", robot_name, "a shipped robot (paper, planar3, ets7) or a URDF file")
      ->required();
  robot->add_option("--end-effector", robot_end_effector, "the task link (default: the one leaf)");
  robot->add_option("--task", robot_task, "planar_position, position or pose (default by base)");
  robot->add_option("--q", robot_q, "joint angles for q0, comma-separated (default: zeros)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;  // prints the help or the parse error
  }

  try {
    if (app.got_subcommand("list")) return List();
    if (app.got_subcommand("keys")) return Keys(keys_name);
    if (app.got_subcommand("run")) {
      if (help_keys) return Keys("");
      if (run_names.empty()) {
        throw UsageError("iac run: name at least one experiment, or all (see `iac list`)");
      }
      return Run(run_names, out_dir, run_sets);
    }
    if (app.got_subcommand("dot")) return Dot(dot_name, dot_sets);
    if (app.got_subcommand("plot")) return Plot(plot_dir);
    if (app.got_subcommand("robot")) {
      return Robot(robot_name, robot_end_effector, robot_task, robot_q);
    }
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailure;
  }
  return 0;
}
