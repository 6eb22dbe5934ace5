#include "cli/mpi_sweep_executor.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace iac::cli {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

bool StatsWanted() {
  const char* value = std::getenv("IAC_SWEEP_MPI_STATS");
  return value != nullptr && *value != '\0' && std::strcmp(value, "0") != 0;
}

}  // namespace

MpiSweepExecutor::MpiSweepExecutor(const std::atomic<bool>* interrupt)
    : interrupt_(interrupt), stats_(StatsWanted()) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI does not allow threads (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  released_.assign(static_cast<std::size_t>(size_), false);
}

MpiSweepExecutor::~MpiSweepExecutor() {
  if (rank_ == 0 && workers_serve_) ReleaseWorkers();
  MPI_Finalize();
}

bool MpiSweepExecutor::AllRanksReady(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  workers_serve_ = all != 0;
  return workers_serve_;
}

void MpiSweepExecutor::Answer(int worker, int index) {
  MPI_Send(&index, 1, MPI_INT, worker, kWorkTag, MPI_COMM_WORLD);
  if (index < 0) released_[static_cast<std::size_t>(worker)] = true;
}

/// Waits for the next message of every worker not yet released and answers it with -1.
void MpiSweepExecutor::ReleaseWorkers() {
  std::vector<char> message;
  for (int worker = 1; worker < size_; ++worker) {
    if (released_[static_cast<std::size_t>(worker)]) continue;
    MPI_Status status;
    MPI_Probe(worker, kRowTag, MPI_COMM_WORLD, &status);
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    message.resize(static_cast<std::size_t>(length));
    MPI_Recv(message.data(), length, MPI_CHAR, worker, kRowTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    Answer(worker, -1);
  }
}

void MpiSweepExecutor::Execute(const std::vector<int>& pending, const RunFunction& run,
                               const RowFunction& finished) {
  std::mutex mutex;  // guards next, error and the calls of `finished`
  std::size_t next = 0;
  std::exception_ptr error;
  const auto take = [&]() -> int {  // under the lock
    const bool stop = error || (interrupt_ != nullptr && interrupt_->load());
    return stop || next >= pending.size() ? -1 : pending[next++];
  };
  const Clock::time_point begin = Clock::now();  // IAC_SWEEP_MPI_STATS
  int local_runs = 0, rows = 0;
  Clock::duration recording{};  // in `finished`: the journal's write and sync, the progress
  const auto deliver = [&](const std::string& message) -> bool {  // under the lock
    try {
      const SweepRow row = SweepRow::FromMessage(message);
      const Clock::time_point start = Clock::now();
      if (!error) finished(row);
      recording += Clock::now() - start;
      ++rows;
      return row.status != SweepStatus::kInterrupted;
    } catch (...) {
      error = std::current_exception();
      return false;
    }
  };
  std::thread local([&] {  // rank 0's own runs; no MPI calls here
    for (;;) {
      int index = -1;
      {
        std::lock_guard<std::mutex> lock(mutex);
        index = take();
      }
      if (index < 0) return;
      const std::string message = run(index).Message();
      std::lock_guard<std::mutex> lock(mutex);
      ++local_runs;
      if (!deliver(message)) return;
    }
  });

  Coordinate(mutex, take, deliver);
  local.join();
  if (stats_ && rows > 0) {
    std::fprintf(stderr,
                 "iac sweep stats: rank 0 ran %d runs on its own thread; recorded %d rows in "
                 "%.3f s: %.1f us per row (the journal's write and fdatasync, the progress "
                 "line)\n",
                 local_runs, rows, Seconds(Clock::now() - begin), Seconds(recording) / rows * 1e6);
  }
  if (error) std::rethrow_exception(error);
}

/// Answers the workers' messages until every worker is released; `next_index` and `deliver`
/// are called under `mutex`.
void MpiSweepExecutor::Coordinate(std::mutex& mutex, const std::function<int()>& next_index,
                                  const std::function<bool(const std::string&)>& deliver) {
  int active = 0;
  for (int worker = 1; worker < size_; ++worker) active += released_[worker] ? 0 : 1;
  std::vector<char> buffer;
  long long messages = 0, idle_polls = 0;       // IAC_SWEEP_MPI_STATS
  Clock::duration busy{}, locked{}, slowest{};  // answering; of it, the lock's wait and hold
  const Clock::time_point begin = Clock::now();
  while (active > 0) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kRowTag, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) {  // polling: a blocking MPI wait would spin on a core that runs runs
      ++idle_polls;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const Clock::time_point start = Clock::now();
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    buffer.resize(static_cast<std::size_t>(length));
    MPI_Recv(buffer.data(), length, MPI_CHAR, status.MPI_SOURCE, kRowTag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    int index = -1;
    const Clock::time_point locking = Clock::now();
    {
      std::lock_guard<std::mutex> lock(mutex);
      const bool more = buffer.empty() || deliver(std::string(buffer.begin(), buffer.end()));
      if (more) index = next_index();
    }
    const Clock::time_point recorded = Clock::now();
    Answer(status.MPI_SOURCE, index);
    if (index < 0) --active;
    const Clock::duration took = Clock::now() - start;
    ++messages;
    busy += took;
    locked += recorded - locking;
    slowest = std::max(slowest, took);
  }
  if (stats_ && messages > 0) {
    const double n = static_cast<double>(messages);
    std::fprintf(
        stderr,
        "iac sweep stats: rank 0 answered %lld messages in %.3f s of %.3f s: %.1f us per "
        "message (the lock and the row's recording %.1f us, MPI %.1f us), slowest %.1f ms; "
        "%lld polls found none\n",
        messages, Seconds(busy), Seconds(Clock::now() - begin), Seconds(busy) / n * 1e6,
        Seconds(locked) / n * 1e6, Seconds(busy - locked) / n * 1e6, Seconds(slowest) * 1e3,
        idle_polls);
  }
}

void MpiSweepExecutor::Serve(const RunFunction& run) {
  std::string message;  // empty: ready for the first run
  long long asked = 0;  // IAC_SWEEP_MPI_STATS
  Clock::duration waited{}, running{};
  for (;;) {
    const Clock::time_point start = Clock::now();
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kRowTag,
             MPI_COMM_WORLD);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kWorkTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const Clock::time_point answered = Clock::now();
    waited += answered - start;
    ++asked;
    if (index < 0) break;
    message = run(index).Message();
    running += Clock::now() - answered;
  }
  if (stats_) {
    std::fprintf(stderr,
                 "iac sweep stats: rank %d ran %lld runs in %.3f s, waited %.3f s for rank 0: "
                 "%.1f us per message\n",
                 rank_, asked - 1, Seconds(running), Seconds(waited),
                 Seconds(waited) / static_cast<double>(asked) * 1e6);
  }
}

}  // namespace iac::cli
