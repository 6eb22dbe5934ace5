#include "cli/sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "cli/signal_guard.h"
#include "cli/sweep_progress.h"
#include "cli/usage_error.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "diagrams/sweep/local_sweep_executor.h"
#include "diagrams/sweep/sweep_reader.h"
#include "diagrams/sweep/sweep_runner.h"
#include "diagrams/sweep/sweep_session.h"
#include "plant/model/robot_model.h"
#ifdef IAC_WITH_MPI
#include "cli/mpi_sweep_executor.h"
#endif

namespace iac::cli {

namespace fs = std::filesystem;

namespace {

SweepPlan ReadPlan(const SweepCommandOptions& options) {
  const std::string file = SweepFile(options.sweep);
  return ReadInput([&] { return SweepReader::ReadFile(file, options.paths); }, file + ": ");
}

/// Runs what the journal in options.out_dir lacks on `executor` (locally, or as MPI rank 0)
/// with the progress line, and writes the table when every run has finished.
int RunSession(const SweepPlan& plan, const SweepCommandOptions& options, SweepExecutor& executor,
               const std::string& where) {
  const std::atomic<bool>& interrupt = SignalGuard::interrupt();
  std::optional<SweepSession> session;
  try {
    session.emplace(
        plan, SweepSessionOptions{options.out_dir, options.resume, &interrupt, options.paths});
  } catch (const std::invalid_argument& e) {
    throw UsageError("iac sweep: " + std::string(e.what()));
  }
  const SweepJournal& journal = session->journal();
  const std::string& name = plan.spec().name;
  std::cerr << "sweep " << name << ": " << plan.size() << " runs";
  if (journal.finished_count() > 0)
    std::cerr << ", " << journal.finished_count() << " finished before";
  std::cerr << ", on " << where << "\n";
  SweepProgress progress(name, plan.size(), journal.finished_count(),
                         journal.count(SweepStatus::kFailed), journal.count(SweepStatus::kDiverged),
                         std::cerr, isatty(STDERR_FILENO) != 0);
  const SweepOutcome outcome =
      session->Run(executor, [&progress](const SweepRow& row) { progress.Finished(row); });
  progress.Finish();
  if (!outcome.complete) {
    std::cerr << "iac sweep: stopped by signal " << SignalGuard::signal_number() << "; the "
              << outcome.finished << " finished runs are kept in " << journal.path()
              << " (finish with `iac sweep " << options.sweep << " --out " << options.out_dir
              << " --resume`)\n";
    return 128 + SignalGuard::signal_number();
  }
  std::cerr << "table in " << session->table_path() << " (plot it with `iac plot "
            << options.out_dir << "`)\n";
  return outcome.failed == 0 ? 0 : kExitFailure;
}

/// Whether mpirun started this process (OpenMPI's or PMIx's variables are set).
bool LaunchedByMpirun() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(variable) != nullptr) return true;
  }
  return false;
}

int LocalThreads(int jobs) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return jobs > 0 ? jobs : cores;
}

#ifdef IAC_WITH_MPI
/// Every rank reads the sweep file; rank 0 keeps the journal and the table, the others
/// serve. Only rank 0 reports a mistake in the file (all ranks find it).
int RunUnderMpi(const SweepCommandOptions& options) {
  MpiSweepExecutor mpi(&SignalGuard::interrupt());
  std::optional<SweepPlan> plan;
  std::exception_ptr error;
  try {
    plan.emplace(ReadPlan(options));
  } catch (...) {
    error = std::current_exception();
  }
  const bool ready = mpi.AllRanksReady(!error);
  if (mpi.rank() != 0) {
    if (!ready) return kExitUsage;
    const SweepRunner runner(*plan, options.out_dir, &SignalGuard::interrupt(), options.paths);
    mpi.Serve([&runner](int index) { return runner.Run(index); });
    return 0;
  }
  if (error) std::rethrow_exception(error);
  if (!ready) throw UsageError("iac sweep: another MPI rank could not read the sweep file");
  if (options.jobs > 0) {
    std::cerr << "iac sweep: --jobs applies to local sweeps; under mpirun every rank runs one "
                 "run at a time\n";
  }
  return RunSession(*plan, options, mpi, std::to_string(mpi.size()) + " MPI ranks");
}
#endif

}  // namespace

bool SweepHasMpi() {
#ifdef IAC_WITH_MPI
  return true;
#else
  return false;
#endif
}

std::string SweepFile(const std::string& name_or_path) {
  const fs::path given(name_or_path);
  if (name_or_path.find('/') != std::string::npos || given.extension() == ".yaml" ||
      given.extension() == ".yml") {
    return name_or_path;
  }
  const fs::path folder = fs::path(ShippedScenarioDirectory()) / "sweeps";
  const fs::path file = folder / (name_or_path + ".yaml");
  if (fs::exists(file)) return file.string();
  std::vector<std::string> names;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  throw UsageError("unknown sweep '" + name_or_path + "'; shipped sweeps: " + list +
                   " (or give the path of a sweep file)");
}

int RunSweepCommand(const SweepCommandOptions& options) {
  const SignalGuard guard;
#ifdef IAC_WITH_MPI
  if (LaunchedByMpirun()) return RunUnderMpi(options);
#else
  if (LaunchedByMpirun()) {  // every rank would run the whole sweep into one folder
    throw UsageError(
        "iac sweep: this iac was built without MPI, so under mpirun every rank would run the "
        "whole sweep; run it without mpirun, or rebuild with MPI (Debian: libopenmpi-dev)");
  }
#endif
  const SweepPlan plan = ReadPlan(options);
  const int threads = std::min(LocalThreads(options.jobs), std::max(1, plan.size()));
  LocalSweepExecutor executor(threads, &SignalGuard::interrupt());
  return RunSession(plan, options, executor,
                    std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
}

namespace {

struct SweepArguments {
  SweepCommandOptions sweep;
  bool allow_any_path = false;
};

}  // namespace

Subcommand AddSweepCommand(CLI::App& iac) {
  auto* sweep = iac.add_subcommand(
      "sweep", std::string("run a sweep file: DIR/sweep.csv, one row per run (this build: ") +
                   (SweepHasMpi() ? "MPI enabled, run it under mpirun -np N" : "no MPI") + ")");
  auto arguments = std::make_shared<SweepArguments>();
  SweepCommandOptions& options = arguments->sweep;
  sweep->add_option("SWEEP", options.sweep, "a sweep file, or a shipped sweep's name")->required();
  sweep->add_option("--out", options.out_dir, "the sweep's folder")->required();
  sweep->add_option("--jobs,-j", options.jobs, "runs in parallel (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_flag("--resume", options.resume,
                  "finish the sweep in --out: run only the runs its journal lacks");
  sweep->add_flag("--allow-any-path", arguments->allow_any_path,
                  "let the sweep's base and the scenario's robot.urdf point outside their folder");
  return {sweep, [arguments] {
            arguments->sweep.paths = PathPolicy{arguments->allow_any_path};
            return RunSweepCommand(arguments->sweep);
          }};
}

}  // namespace iac::cli
