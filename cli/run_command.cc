#include "cli/run_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "cli/animate_command.h"
#include "cli/keys_command.h"
#include "cli/scenario_arguments.h"
#include "cli/signal_guard.h"
#include "cli/usage_error.h"
#include "diagrams/run/experiment_runner.h"

namespace iac::cli {
namespace {

/// One line of figures of merit for a finished run (errors in m, torque in N m).
std::string SummaryLine(const ExperimentRun& run) {
  const RunSummary& s = run.summary;
  std::ostringstream line;
  line << std::setprecision(4) << run.scenario.name << ": rms " << s.rms_error_m << " m, max "
       << s.max_error_m << " m, final " << s.final_error_m << " m";
  if (!run.scenario.path.obstacles.empty())
    line << ", clearance " << s.obstacle_clearance_m << " m";
  if (run.scenario.task.kind == TaskKind::kPose) {
    line << ", attitude rms " << s.orientation_rms_deg << " deg";
  }
  line << ", peak torque " << s.peak_torque_Nm << " N m, ";
  if (s.interrupted) {
    line << "interrupted at " << s.end_time_s << " s";
  } else if (s.diverged) {
    line << "diverged at " << s.diverged_at_s << " s (" << s.stop_reason << ")";
  } else {
    line << "not diverged";
  }
  line << ", " << s.steps << " steps, " << s.wall_time_s << " s wall";
  return line.str();
}

/// The runs' results, printed in the order of the scenarios as they become available.
class OrderedPrinter {
 public:
  explicit OrderedPrinter(std::size_t count) : lines_(count) {}
  void Set(std::size_t index, std::string line, bool to_stderr) {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_[index] = Line{std::move(line), to_stderr};
    for (; next_ < lines_.size() && lines_[next_]; ++next_) Print(*lines_[next_]);
  }
  /// Prints the lines still waiting for an earlier one (which an interrupt never ran).
  void Flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (; next_ < lines_.size(); ++next_) {
      if (lines_[next_]) Print(*lines_[next_]);
    }
  }

 private:
  struct Line {
    std::string text;
    bool to_stderr;
  };
  static void Print(const Line& line) {
    (line.to_stderr ? std::cerr : std::cout) << line.text << std::endl;
  }

  std::mutex mutex_;
  std::vector<std::optional<Line>> lines_;
  std::size_t next_ = 0;
};

}  // namespace

int RunScenarios(const std::vector<Scenario>& scenarios, const RunCommandOptions& options) {
  const SignalGuard guard;
  const std::atomic<bool>& interrupt = SignalGuard::interrupt();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::clamp(options.jobs > 0 ? options.jobs : cores, 1,
                              std::max<int>(1, static_cast<int>(scenarios.size())));
  const bool progress_line = jobs == 1 && isatty(fileno(stderr)) != 0;

  // Read once, before any run: a missing three.js fails here, not after the runs.
  std::optional<AnimationPage> page;
  if (options.animate && !options.out_dir.empty()) page.emplace(MakeAnimationPage());
  OrderedPrinter printer(scenarios.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> failures{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < scenarios.size() && !interrupt.load(); i = next++) {
      const Scenario& scenario = scenarios[i];
      RunOptions run_options{options.out_dir, nullptr, &interrupt, options.paths};
      if (progress_line) {
        run_options.progress = [&scenario](double t) {
          std::cerr << scenario.name << ": t = " << t << " / " << scenario.duration << " s\r"
                    << std::flush;
        };
      }
      try {
        const ExperimentRun run = RunExperiment(scenario, run_options);
        if (progress_line) std::cerr << std::string(60, ' ') << "\r" << std::flush;
        std::string line = SummaryLine(run);
        if (page) {
          const std::string html = AnimationPathFor(run.csv_path);
          WriteRunAnimation(*page, scenario, run.csv_path, html, options.paths, options.packages);
          line += "\n  animation: " + html;
        }
        printer.Set(i, line, false);
      } catch (const std::exception& e) {
        printer.Set(i, "iac run: " + scenario.name + " failed: " + e.what(), true);
        ++failures;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& thread : threads) thread.join();
  printer.Flush();

  if (!options.out_dir.empty() && failures < static_cast<int>(scenarios.size())) {
    std::cerr << "results in " << options.out_dir << "/ (plot them with `iac plot "
              << options.out_dir << "`)\n";
  }
  if (interrupt.load()) {
    std::cerr << "iac run: stopped by signal " << SignalGuard::signal_number() << "\n";
    return 128 + SignalGuard::signal_number();
  }
  return failures == 0 ? 0 : kExitFailure;
}

namespace {

struct RunArguments {
  std::vector<std::string> names;
  std::vector<std::string> package_paths;
  ScenarioOptions scenario;
  RunCommandOptions run;
  bool help_keys = false;
};

int Run(RunArguments& arguments) {
  if (arguments.help_keys) return PrintKeys("");
  if (arguments.names.empty()) {
    throw UsageError("iac run: name at least one scenario, or all (see `iac list`)");
  }
  arguments.run.paths = arguments.scenario.policy();
  arguments.run.packages = ParsePackagePaths(arguments.package_paths);
  return RunScenarios(LoadScenarios(arguments.names, arguments.scenario.sets, arguments.run.paths),
                      arguments.run);
}

}  // namespace

Subcommand AddRunCommand(CLI::App& iac) {
  auto* run =
      iac.add_subcommand("run", "run scenarios: DIR/NAME.csv, .summary.json, .scenario.yaml");
  auto arguments = std::make_shared<RunArguments>();
  run->add_option("NAME", arguments->names,
                  "shipped scenarios (see `iac list`), YAML files, or all");
  run->add_option("--out", arguments->run.out_dir, "output directory")->capture_default_str();
  run->add_option("--jobs,-j", arguments->run.jobs, "runs in parallel (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--help-keys", arguments->help_keys, "list the old flat --set keys");
  run->add_flag("--animate", arguments->run.animate,
                "also write each run's animation, DIR/NAME.html (see `iac animate`)");
  run->add_option("--package-path", arguments->package_paths,
                  "NAME=DIR: the folder of the URDF's package://NAME/ meshes (repeatable)");
  AddScenarioOptions(run, &arguments->scenario);
  return {run, [arguments] { return Run(*arguments); }};
}

}  // namespace iac::cli
