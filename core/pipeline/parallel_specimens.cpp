#include "core/pipeline/parallel_specimens.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ms::pipeline {

void forEachSpecimen(int count, int workers, const Progress& progress, const std::string& stage,
                     const std::function<void(int, const Progress&)>& job) {
  if (count <= 0) return;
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
      const int index = next.fetch_add(1);
      if (index >= count) return;
      try {
        job(index, jobProgress(index));
        std::lock_guard<std::mutex> lock(mutex);
        fractions[index] = 1.0;
      } catch (...) {
        errors[index] = std::current_exception();
        failed.store(true);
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
