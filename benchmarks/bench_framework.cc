// Framework overhead. BM_PassThrough3 mirrors Drake's framework benchmark of the same name
// (three cascaded pass-throughs of 7 elements: change the input, evaluate the output);
// Drake publishes about 492 ns on its machine; our target is at most 100 ns.
// BM_CsvLogWriterRow is the CSV side of logging: one row of 36 full-precision doubles
// (fig2's width) formatted and buffered, its share of the 64 KiB writes and of the syncs
// every MiB included: the work of the thread a run's LogObserverThread gives it to.
// BM_LogObserverThreadRow is what a row costs the simulation's thread instead.

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "framework/csv_log_writer.h"
#include "framework/diagram_builder.h"
#include "framework/log_observer_thread.h"
#include "framework/primitives/integrator.h"
#include "framework/primitives/pass_through.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/simulator.h"

namespace iac {
namespace {

std::unique_ptr<Diagram> PassThrough3() {
  DiagramBuilder builder("pass_through3");
  auto& a = builder.Add<PassThrough>("a", 7);
  auto& b = builder.Add<PassThrough>("b", 7);
  auto& c = builder.Add<PassThrough>("c", 7);
  builder.Connect(a.output("y"), b.input("u"));
  builder.Connect(b.output("y"), c.input("u"));
  builder.ExportInput(a.input("u"), "u");
  builder.ExportOutput(c.output("y"), "y");
  return builder.Build();
}

void BM_PassThrough3(benchmark::State& state) {
  auto diagram = PassThrough3();
  auto context = diagram->CreateDefaultContext();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(7);
  const OutputPort& y = diagram->output("y");
  for (auto _ : state) {
    u[0] += 1.0;
    context->FixInput(0, u);
    benchmark::DoNotOptimize(context->Eval(y).data());
  }
}
BENCHMARK(BM_PassThrough3);

/// One RK4 step of an integrator fed by a sample-and-hold of its own state.
void BM_SampledIntegratorStep(benchmark::State& state) {
  DiagramBuilder builder("sampled");
  auto& integ = builder.Add<Integrator>("i", Eigen::VectorXd::Ones(7));
  auto& hold = builder.Add<ZeroOrderHold>("hold", 1e-3, Eigen::VectorXd::Zero(7));
  builder.Connect(integ.output("y"), hold.input("u"));
  builder.Connect(hold.output("y"), integ.input("u"));
  auto diagram = builder.Build();
  Simulator sim(*diagram);
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    sim.AdvanceTo(t);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampledIntegratorStep);

void BM_CsvLogWriterRow(benchmark::State& state) {
  const int columns = 36;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  Eigen::VectorXd row(columns);
  for (int c = 0; c < columns; ++c) row[c] = value(random);
  const std::string path = std::filesystem::temp_directory_path().string() + "/bench_csv_" +
                           std::to_string(getpid()) + ".csv";
  CsvLogWriter csv(path, std::vector<std::string>(columns, "x"));
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    row[0] = t;
    csv.OnRow(t, row);
  }
  csv.Commit();
  state.SetBytesProcessed(static_cast<int64_t>(std::filesystem::file_size(path)));
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove(path);
}
BENCHMARK(BM_CsvLogWriterRow);

/// Counts its rows (the least an observer can do).
struct RowCount : LogObserver {
  void OnRow(double, const Eigen::Ref<const Eigen::VectorXd>&) override { ++rows; }
  long rows = 0;
};

/// What a row costs the simulation's thread when its observers run on a LogObserverThread:
/// the copy into the queue and its share of the batch hand-overs (the observer is trivial,
/// so the thread never holds the caller back). fig4-ext's default width (41 columns).
void BM_LogObserverThreadRow(benchmark::State& state) {
  const int columns = 41;
  Eigen::VectorXd row = Eigen::VectorXd::LinSpaced(columns, -1.0, 1.0);
  RowCount count;
  LogObserverThread thread(columns, {&count});
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    thread.OnRow(t, row);
  }
  thread.Finish();
  if (count.rows != state.iterations()) state.SkipWithError("rows were lost");
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LogObserverThreadRow);

}  // namespace
}  // namespace iac

BENCHMARK_MAIN();
