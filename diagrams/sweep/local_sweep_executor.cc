#include "diagrams/sweep/local_sweep_executor.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

namespace iac {

void LocalSweepExecutor::Execute(const std::vector<int>& pending, const RunFunction& run,
                                 const RowFunction& finished) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // one `finished` at a time
  std::exception_ptr error;
  const auto stopped = [&] {
    return failed.load() || (interrupt_ != nullptr && interrupt_->load());
  };
  const auto worker = [&] {
    for (std::size_t i = next++; i < pending.size() && !stopped(); i = next++) {
      const SweepRow row = run(pending[i]);
      std::lock_guard<std::mutex> lock(mutex);
      if (error) return;
      try {
        finished(row);
      } catch (...) {
        error = std::current_exception();
        failed.store(true);
      }
    }
  };
  const int threads = std::clamp(threads_, 1, std::max(1, static_cast<int>(pending.size())));
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(worker);
  worker();
  for (std::thread& helper : helpers) helper.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace iac
