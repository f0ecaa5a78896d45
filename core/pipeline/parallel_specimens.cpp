#include "core/pipeline/parallel_specimens.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ms::pipeline {

void forEachSpecimen(int count, int workers, const Progress& progress, const std::string& stage,
                     const std::function<void(int, const Progress&)>& job) {
  forEachSpecimen(count, workers, progress, stage, job, {}, 0);
}

void forEachSpecimen(int count, int workers, const Progress& progress, const std::string& stage,
                     const std::function<void(int, const Progress&)>& job, const std::vector<std::size_t>& bytes,
                     std::size_t budgetBytes) {
  if (count <= 0) return;
  const bool budgeted = !bytes.empty();
  std::mutex budgetMutex;
  std::condition_variable budgetFreed;
  std::size_t inFlightBytes = 0;
  int inFlightJobs = 0;
  std::mutex mutex;
  std::vector<double> fractions(count, 0.0);
  std::vector<std::exception_ptr> errors(count);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};

  auto jobProgress = [&](int index) {
    // Reports the mean fraction of all jobs through the parent (serialized), then lets the parent's
    // cancellation flag stop this job.
    return Progress(
        [&, index](double fraction, const std::string& what) {
          {
            std::lock_guard<std::mutex> lock(mutex);
            fractions[index] = std::clamp(fraction, 0.0, 1.0);
            double sum = 0.0;
            for (double f : fractions) sum += f;
            progress.report(sum / count, stage + ": " + what);
          }
          progress.throwIfCancelled();
        },
        nullptr);
  };
  auto worker = [&]() {
    for (;;) {
      if (failed.load()) return;
      int index = 0;
      if (budgeted) {
        // Take the next index and wait until it fits (or nothing else runs).
        std::unique_lock<std::mutex> lock(budgetMutex);
        index = next.fetch_add(1);
        if (index >= count) return;
        budgetFreed.wait(lock, [&] { return inFlightJobs == 0 || inFlightBytes + bytes[index] <= budgetBytes; });
        inFlightBytes += bytes[index];
        ++inFlightJobs;
      } else {
        index = next.fetch_add(1);
        if (index >= count) return;
      }
      try {
        job(index, jobProgress(index));
        std::lock_guard<std::mutex> lock(mutex);
        fractions[index] = 1.0;
      } catch (...) {
        errors[index] = std::current_exception();
        failed.store(true);
      }
      if (budgeted) {
        std::lock_guard<std::mutex> lock(budgetMutex);
        inFlightBytes -= bytes[index];
        --inFlightJobs;
        budgetFreed.notify_all();
      }
    }
  };
  const int threads = std::clamp(workers, 1, count);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  progress.step(1.0, stage);
}

}  // namespace ms::pipeline
