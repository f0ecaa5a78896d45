// The GUI's background runner: work runs off the GUI thread, results are applied on it, the
// Cancel flag reaches ms::Progress and turns into CancelledError, later jobs still run.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <thread>

#include "app/gui/task_runner.h"
#include "core/common/errors.h"

namespace {

using ms::gui::TaskRunner;

QCoreApplication& application() {
  static int argc = 1;
  static char name[] = "test_gui";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* app = QCoreApplication::instance() ? QCoreApplication::instance() : new QCoreApplication(argc, argv);
  return *app;
}

// Runs the event loop until the runner reports idle (or 20 s pass).
bool waitForIdle(TaskRunner& runner) {
  QEventLoop loop;
  bool idle = false;
  QObject::connect(&runner, &TaskRunner::idle, &loop, [&] {
    idle = true;
    loop.quit();
  });
  QTimer::singleShot(20000, &loop, &QEventLoop::quit);
  if (runner.busy()) loop.exec();
  return idle || !runner.busy();
}

TEST(TaskRunner, WorksOffTheGuiThreadAndAppliesOnIt) {
  application();
  TaskRunner runner;
  QThread* workThread = nullptr;
  QThread* applyThread = nullptr;
  int applied = 0;
  runner.submit("sum", [&](const ms::Progress& progress) {
    workThread = QThread::currentThread();
    for (int i = 0; i < 10; ++i) progress.step(i / 10.0, "adding");
    return TaskRunner::Apply([&] {
      applyThread = QThread::currentThread();
      ++applied;
    });
  });
  ASSERT_TRUE(waitForIdle(runner));
  EXPECT_EQ(applied, 1);
  EXPECT_NE(workThread, QThread::currentThread());
  EXPECT_EQ(applyThread, QThread::currentThread());
}

TEST(TaskRunner, CancelStopsTheRunningJobWithCancelledErrorAndLaterJobsRun) {
  application();
  TaskRunner runner;
  std::atomic<bool> running{false};
  bool cancelledReported = false;
  bool otherError = false;
  int appliedAfter = 0;
  runner.setErrorHandler([&](const QString&, std::exception_ptr error) {
    try {
      std::rethrow_exception(error);
    } catch (const ms::CancelledError&) {
      cancelledReported = true;
    } catch (...) {
      otherError = true;
    }
  });
  runner.submit("endless", [&](const ms::Progress& progress) -> TaskRunner::Apply {
    running = true;
    for (long i = 0;; ++i) {  // only cancellation ends this
      progress.step(0.5, "waiting");
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  // Press "Cancel" once the job is under way, then queue another job.
  QTimer::singleShot(50, &runner, [&] {
    while (!running) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    runner.cancel();
    runner.submit("after", [&](const ms::Progress&) { return TaskRunner::Apply([&] { ++appliedAfter; }); });
  });
  QEventLoop loop;
  QTimer::singleShot(100, &loop, &QEventLoop::quit);
  loop.exec();
  ASSERT_TRUE(waitForIdle(runner));
  EXPECT_TRUE(cancelledReported);
  EXPECT_FALSE(otherError);
  EXPECT_EQ(appliedAfter, 1);
}

TEST(TaskRunner, LibraryErrorsReachTheErrorHandlerOnTheGuiThread) {
  application();
  TaskRunner runner;
  std::string message;
  QThread* handlerThread = nullptr;
  runner.setErrorHandler([&](const QString& title, std::exception_ptr error) {
    handlerThread = QThread::currentThread();
    try {
      std::rethrow_exception(error);
    } catch (const ms::Error& e) {
      message = title.toStdString() + ": " + e.what();
    }
  });
  runner.submit("Opening x.ply", [](const ms::Progress&) -> TaskRunner::Apply {
    throw ms::FileError("x.ply", "cannot be opened");
  });
  ASSERT_TRUE(waitForIdle(runner));
  EXPECT_EQ(handlerThread, QThread::currentThread());
  EXPECT_NE(message.find("Opening x.ply"), std::string::npos);
  EXPECT_NE(message.find("x.ply"), std::string::npos);
}

}  // namespace
