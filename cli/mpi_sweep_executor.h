#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "diagrams/sweep/sweep_executor.h"

namespace iac::cli {

/// Runs a sweep's runs on the ranks of an MPI job (`mpirun -np N iac sweep ...`; compiled
/// only when CMake finds MPI). Every rank reads the sweep file itself; rank 0 keeps the
/// journal and the table (SweepSession) and hands out run indices one at a time as ranks ask
/// for work, so uneven runs balance, and it runs runs itself on a second thread while its
/// main thread (the only one that calls MPI) coordinates. Each rank runs one run at a time.
/// A row travels as SweepRow::Message text; the table is the one a local sweep writes.
///
/// Protocol: a worker (rank > 0) sends its last row (empty at first) with tag kRowTag; rank
/// 0 answers with the next index (tag kWorkTag), or -1 when there is none, the sweep is
/// interrupted, or the worker's run came back interrupted (a rank that got SIGINT or SIGTERM
/// gets no more work).
///
/// With IAC_SWEEP_MPI_STATS set (to anything but 0) in its environment, every rank prints one
/// line on stderr when it stops: rank 0 what answering the workers cost it (per message: the
/// whole, recording the row, and the MPI calls), each worker how long it waited for its next
/// index (docs/cluster.md, "Is rank 0 the bottleneck?").
class MpiSweepExecutor : public SweepExecutor {
 public:
  /// Initializes MPI (MPI_THREAD_FUNNELED); throws std::runtime_error if it cannot.
  /// `interrupt` (may be null) stops handing out runs.
  explicit MpiSweepExecutor(const std::atomic<bool>* interrupt);
  /// Rank 0 first tells every worker still waiting to stop; then MPI_Finalize.
  ~MpiSweepExecutor() override;
  MpiSweepExecutor(const MpiSweepExecutor&) = delete;
  MpiSweepExecutor& operator=(const MpiSweepExecutor&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Whether `ok` holds on every rank (collective: every rank calls it once, after reading
  /// the sweep file and before Execute or Serve). From then on rank 0 is sure the workers
  /// serve, and releases them on every way out.
  bool AllRanksReady(bool ok);

  /// Rank 0: hands `pending` out to the workers and to its own run thread; rows arrive at
  /// `finished` one at a time. Returns when every rank has stopped.
  void Execute(const std::vector<int>& pending, const RunFunction& run,
               const RowFunction& finished) override;
  /// Ranks > 0: asks rank 0 for runs and runs them until told to stop.
  void Serve(const RunFunction& run);

 private:
  static constexpr int kRowTag = 1;
  static constexpr int kWorkTag = 2;

  void Coordinate(std::mutex& mutex, const std::function<int()>& next_index,
                  const std::function<bool(const std::string&)>& deliver);
  void Answer(int worker, int index);
  void ReleaseWorkers();

  const std::atomic<bool>* interrupt_;
  bool stats_ = false;  // IAC_SWEEP_MPI_STATS
  int rank_ = 0;
  int size_ = 1;
  bool workers_serve_ = false;
  std::vector<bool> released_;  // rank 0: which workers were told to stop
};

}  // namespace iac::cli
