#pragma once
// Runs long work (loading, checking) off the GUI thread, one job at a time, in submission order.
// A job computes on a worker thread and returns a closure that applies its result on the GUI
// thread; ms::Error and CancelledError travel back as exceptions and are handled by the caller's
// error handler there. Progress and the Cancel button meet in one std::atomic<bool>.
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <deque>
#include <exception>
#include <functional>

#include "core/common/progress.h"

namespace ms::gui {

class TaskRunner : public QObject {
  Q_OBJECT
public:
  using Apply = std::function<void()>;
  using Work = std::function<Apply(const ms::Progress&)>;
  using ErrorHandler = std::function<void(const QString& title, std::exception_ptr error)>;

  explicit TaskRunner(QObject* parent = nullptr);
  ~TaskRunner() override;

  void setErrorHandler(ErrorHandler handler) { onError_ = std::move(handler); }
  void submit(const QString& title, Work work);
  bool busy() const { return running_ || !pending_.empty(); }

public slots:
  void cancel();  // cancels the running job and drops the pending ones

signals:
  void started(const QString& title);
  void progressed(double fraction, const QString& stage);
  void finished();  // one job done (applied, failed or cancelled)
  void idle();      // nothing running and nothing pending

private:
  struct Job {
    QString title;
    Work work;
  };
  struct Outcome {
    Apply apply;
    std::exception_ptr error;
  };

  void startNext();
  void jobDone();

  std::deque<Job> pending_;
  QString currentTitle_;
  bool running_ = false;
  std::atomic<bool> cancel_{false};
  std::atomic<int> lastPercent_{-1};
  QFutureWatcher<Outcome> watcher_;
  ErrorHandler onError_;
};

}  // namespace ms::gui
