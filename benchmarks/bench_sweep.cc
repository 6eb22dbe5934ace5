// Sweeps on local threads: 16 runs of fig4-ext (200 kg payload unknown, IAC, extended law,
// 10 s at 1 ms, logging to the summary only: retention none) through SweepRunner on a
// LocalSweepExecutor of 1 and of 2 threads, each run its own diagram and context. Target:
// BM_SweepFig4Ext16/1 / BM_SweepFig4Ext16/2 >= 1.8 on 2 free cores. The tables of both are
// checked equal before timing (a parallel sweep that computes something else is no faster).
// process_cpu_s, the CPU time of all threads, shows whether the threads add work. Six
// repetitions each; read the medians of a run with --benchmark_enable_random_interleaving=true
// (the two interleaved, so a drift of the machine's speed, a third within seconds on a
// virtual machine, hits both).
// For MPI ranks instead of threads: scripts/bench-sweep-mpi.sh.

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "diagrams/sweep/local_sweep_executor.h"
#include "diagrams/sweep/sweep_reader.h"
#include "diagrams/sweep/sweep_runner.h"

namespace iac {
namespace {

/// User and system CPU time of every thread of this process, s.
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

/// 16 repetitions of fig4-ext (a random section without draws).
const SweepPlan& Plan() {
  static const SweepPlan plan =
      SweepReader::ReadText("base: fig4-ext\nrandom: {samples: 16}\n", "bench_sweep.yaml", ".");
  return plan;
}

/// The rows of every run on `threads` threads, by index.
std::vector<std::string> RunSweep(int threads) {
  const SweepRunner runner(Plan(), "", nullptr, {});
  std::vector<int> pending(static_cast<std::size_t>(Plan().size()));
  for (int i = 0; i < Plan().size(); ++i) pending[static_cast<std::size_t>(i)] = i;
  std::vector<std::string> rows(pending.size());
  LocalSweepExecutor(threads, nullptr)
      .Execute(
          pending, [&runner](int index) { return runner.Run(index); },
          [&rows](const SweepRow& row) { rows[static_cast<std::size_t>(row.index)] = row.line; });
  return rows;
}

void BM_SweepFig4Ext16(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  static const std::vector<std::string> sequential = RunSweep(1);
  if (threads > 1 && RunSweep(threads) != sequential) {
    state.SkipWithError("the parallel sweep's rows differ from the sequential one's");
    return;
  }
  const double cpu_before = ProcessCpuSeconds();
  for (auto _ : state) benchmark::DoNotOptimize(RunSweep(threads));
  state.counters["runs/s"] =
      benchmark::Counter(static_cast<double>(Plan().size()), benchmark::Counter::kIsRate);
  // All threads' CPU time: equal for 1 and 2 threads when the runs share nothing, so that
  // on 2 free cores the wall time halves (a shared machine's load hides that in real_time).
  state.counters["process_cpu_s"] = ProcessCpuSeconds() - cpu_before;
}
BENCHMARK(BM_SweepFig4Ext16)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Iterations(1)
    ->Repetitions(6)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace iac

BENCHMARK_MAIN();
