#include "cli/mpi_sweep_executor.h"

#include <mpi.h>

#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace iac::cli {

MpiSweepExecutor::MpiSweepExecutor(const std::atomic<bool>* interrupt) : interrupt_(interrupt) {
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
  const auto deliver = [&](const std::string& message) -> bool {  // under the lock
    try {
      const SweepRow row = SweepRow::FromMessage(message);
      if (!error) finished(row);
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
      if (!deliver(message)) return;
    }
  });

  Coordinate(mutex, take, deliver);
  local.join();
  if (error) std::rethrow_exception(error);
}

/// Answers the workers' messages until every worker is released; `next_index` and `deliver`
/// are called under `mutex`.
void MpiSweepExecutor::Coordinate(std::mutex& mutex, const std::function<int()>& next_index,
                                  const std::function<bool(const std::string&)>& deliver) {
  int active = 0;
  for (int worker = 1; worker < size_; ++worker) active += released_[worker] ? 0 : 1;
  std::vector<char> buffer;
  while (active > 0) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kRowTag, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) {  // polling: a blocking MPI wait would spin on a core that runs runs
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    buffer.resize(static_cast<std::size_t>(length));
    MPI_Recv(buffer.data(), length, MPI_CHAR, status.MPI_SOURCE, kRowTag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    int index = -1;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const bool more = buffer.empty() || deliver(std::string(buffer.begin(), buffer.end()));
      if (more) index = next_index();
    }
    Answer(status.MPI_SOURCE, index);
    if (index < 0) --active;
  }
}

void MpiSweepExecutor::Serve(const RunFunction& run) {
  std::string message;  // empty: ready for the first run
  for (;;) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kRowTag,
             MPI_COMM_WORLD);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kWorkTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    message = run(index).Message();
  }
}

}  // namespace iac::cli
