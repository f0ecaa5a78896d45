#pragma once
// Progress reporting and cancellation for long operations. Every long core function takes a
// `const Progress&`; a default-constructed one reports nothing and never cancels.
#include <atomic>
#include <functional>
#include <string>

#include "core/common/errors.h"

namespace ms {

class Progress {
public:
  // fraction in [0, 1] of the whole operation; stage is a short human-readable label.
  using Callback = std::function<void(double fraction, const std::string& stage)>;

  Progress() = default;
  Progress(Callback callback, const std::atomic<bool>* cancel) : callback_(std::move(callback)), cancel_(cancel) {}

  bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
  // Throws CancelledError when cancellation was requested. Call at safe points.
  void throwIfCancelled() const {
    if (cancelled()) throw CancelledError();
  }
  void report(double fraction, const std::string& stage) const {
    if (callback_) callback_(fraction, stage);
  }
  // Reports and then checks for cancellation: the usual call inside loops.
  void step(double fraction, const std::string& stage) const {
    report(fraction, stage);
    throwIfCancelled();
  }
  // A view of the sub-range [begin, end] of this operation, for nested steps.
  Progress sub(double begin, double end) const {
    if (!callback_) return Progress(nullptr, cancel_);
    Callback parent = callback_;
    return Progress([parent, begin, end](double f, const std::string& s) { parent(begin + (end - begin) * f, s); },
                    cancel_);
  }

private:
  Callback callback_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace ms
