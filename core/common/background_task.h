#pragma once
// One piece of work started on a second thread and collected later, for overlapping two
// independent stages of an algorithm. With `concurrent` false the work runs on the calling thread
// when get() is first called, so the results are the same either way (only the timing differs).
#include <exception>
#include <functional>
#include <optional>
#include <thread>
#include <utility>

namespace ms {

template <class T>
class BackgroundTask {
public:
  BackgroundTask(bool concurrent, std::function<T()> work) : work_(std::move(work)) {
    if (concurrent) thread_ = std::thread([this] { run(); });
  }
  // Waits for the work: an exception on the calling thread never leaves it running on freed data.
  ~BackgroundTask() { wait(); }
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  // The work's result; rethrows the work's exception.
  T& get() {
    wait();
    if (!thread_.joinable() && !finished_) run();
    if (failure_) std::rethrow_exception(failure_);
    return *result_;
  }

private:
  void run() {
    try {
      result_.emplace(work_());
    } catch (...) {
      failure_ = std::current_exception();
    }
    finished_ = true;
  }
  void wait() {
    if (thread_.joinable()) thread_.join();
  }

  std::function<T()> work_;
  std::optional<T> result_;
  std::exception_ptr failure_;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace ms
