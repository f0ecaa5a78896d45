#include "app/gui/task_runner.h"

#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>

namespace ms::gui {

TaskRunner::TaskRunner(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::finished, this, &TaskRunner::jobDone);
}

TaskRunner::~TaskRunner() {
  cancel();
  watcher_.waitForFinished();
}

void TaskRunner::submit(const QString& title, Work work) {
  pending_.push_back({title, std::move(work)});
  if (!running_) startNext();
}

void TaskRunner::cancel() {
  pending_.clear();
  if (running_) cancel_.store(true);
}

void TaskRunner::startNext() {
  if (pending_.empty()) {
    emit idle();
    return;
  }
  Job job = std::move(pending_.front());
  pending_.pop_front();
  running_ = true;
  currentTitle_ = job.title;
  cancel_.store(false);
  lastPercent_.store(-1);
  emit started(job.title);
  // Reports at most once per percent, queued to the GUI thread.
  ms::Progress progress(
      [this](double fraction, const std::string& stage) {
        const int percent = static_cast<int>(std::lround(100.0 * fraction));
        if (lastPercent_.exchange(percent) == percent) return;
        const QString text = QString::fromStdString(stage);
        QMetaObject::invokeMethod(this, [this, fraction, text] { emit progressed(fraction, text); },
                                  Qt::QueuedConnection);
      },
      &cancel_);
  watcher_.setFuture(QtConcurrent::run([work = std::move(job.work), progress]() -> Outcome {
    Outcome outcome;
    try {
      outcome.apply = work(progress);
    } catch (...) {
      outcome.error = std::current_exception();
    }
    return outcome;
  }));
}

void TaskRunner::jobDone() {
  Outcome outcome = watcher_.result();
  running_ = false;
  if (outcome.error) {
    if (onError_) onError_(currentTitle_, outcome.error);
  } else if (outcome.apply) {
    try {
      outcome.apply();
    } catch (...) {
      if (onError_) onError_(currentTitle_, std::current_exception());
    }
  }
  emit finished();
  startNext();
}

}  // namespace ms::gui
