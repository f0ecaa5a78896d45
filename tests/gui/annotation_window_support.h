#pragma once
// What the annotation window's GUI tests share (one program, test_annotation_window): the Qt
// application with a scratch home, scratch folders, waiting on the event loop, simulated mouse
// events and screenshots to <build>/test-artifacts/gui/. Inline, so the process has one
// QApplication however many files use it. Needs an X display (xvfb-run).
#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPixmap>
#include <QScreen>
#include <QThread>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/gui/main_window.h"

namespace ms::test::annotation {

namespace fs = std::filesystem;

inline char programName[] = "test_annotation_window";
inline char* arguments[] = {programName, nullptr};  // argv is null-terminated

// One QApplication for the process, made only when there is a display; settings and recovery
// files go to a scratch home, not the user's.
inline QApplication* application(const fs::path& home) {
  // Never destroyed: tearing Qt down after VTK's statics at exit crashes; the process ends anyway.
  static QApplication* app = nullptr;
  if (app == nullptr) {
    // A child process (the kill test) inherits its parent's scratch home: the same recovery folder.
    if (std::getenv("MORPHOSPHERE_TEST_CHILD_DIR") == nullptr) {
      fs::create_directories(home);
      qputenv("XDG_CONFIG_HOME", QByteArray::fromStdString((home / "config").string()));
      qputenv("XDG_DATA_HOME", QByteArray::fromStdString((home / "data").string()));
      qputenv("XDG_CACHE_HOME", QByteArray::fromStdString((home / "cache").string()));  // conformal maps
    }
    static int argc = 1;
    app = new QApplication(argc, arguments);
    QApplication::setOrganizationName(QStringLiteral("MorphoSphere"));
    QApplication::setApplicationName(QStringLiteral("MorphoSphere"));
  }
  return app;
}

inline fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("morphosphere_annotation_" + name + "_" +
                                                       std::to_string(QCoreApplication::applicationPid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// Runs the event loop until `done` or the timeout; false on timeout.
template <typename Predicate>
bool waitFor(Predicate done, int timeoutMs = 20000) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > timeoutMs) return false;
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
  return true;
}

inline void mouse(QWidget& widget, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent event(type, at, widget.mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(&widget, &event);
}

inline void click(QWidget& widget, QPointF at) {
  mouse(widget, QEvent::MouseButtonPress, at, Qt::LeftButton);
  mouse(widget, QEvent::MouseButtonRelease, at, Qt::NoButton);
}

inline void saveScreenshot(ms::gui::MainWindow& window, const std::string& name) {
  const fs::path folder = fs::path(MORPHOSPHERE_BINARY_DIR) / "test-artifacts" / "gui";
  fs::create_directories(folder);
  window.scene().refresh();
  QApplication::processEvents();
  const QPixmap pixmap = window.screen()->grabWindow(window.winId());
  EXPECT_TRUE(pixmap.save(QString::fromStdString((folder / name).string()), "PNG")) << name;
}

// The middle value (the upper one of an even count).
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace ms::test::annotation
