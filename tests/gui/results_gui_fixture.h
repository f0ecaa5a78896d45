#pragma once
// The results window's GUI tests share one program (test_gui_results): the Qt application, the
// scratch folder, the bundled sample and the fixture that opens the main window with its results
// controller and runs the analysis from the Analysis panel. Screenshots go to
// <build>/test-artifacts/gui-results/. Needs an X display (xvfb-run).
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QXmlStreamReader>
#include <QElapsedTimer>
#include <QImage>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QToolTip>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <xcb/xcb.h>

#include "app/gui/main_window.h"
#include "app/gui/results/analysis_panel.h"
#include "app/gui/results/desktop_platform.h"
#include "app/gui/results/export_figure_dialog.h"
#include "app/gui/results/pca_scatter_widget.h"
#include "app/gui/results/results_controller.h"
#include "app/gui/results/results_folder.h"
#include "app/gui/results/results_window.h"
#include "app/gui/results/run_report_rows.h"
#include "app/gui/scene_widget.h"
#include "core/analysis/morph.h"
#include "core/io/mesh_io.h"
#include "core/mesh/icosphere.h"
#include "core/topology/topology_check.h"
#include "viz/io/mesh_loader.h"
#include "viz/views/figure.h"
#include "core/sample/sample_project.h"
#include "tests/common/process_scratch.h"
#include "tests/render/require_display.h"

namespace ms::test::results_gui {

namespace fs = std::filesystem;
using namespace ms;
using namespace ms::gui;

inline const ms::test::ProcessScratch scratch("ms_test_gui_results_");  // one for the program

inline fs::path artefacts() {
  const fs::path dir = fs::path(MORPHOSPHERE_BINARY_DIR) / "test-artifacts" / "gui-results";
  fs::create_directories(dir);
  return dir;
}

// Xvfb resets itself when its last client disconnects, and refuses connections while it does: the
// previous test program's exit can make this one's QApplication fail to connect (qFatal). One
// connection, opened with retries and held for the program's life, waits the reset out and keeps
// the server from resetting under the tests.
inline void holdDisplayConnection() {
  static xcb_connection_t* held = nullptr;
  if (std::getenv("DISPLAY") == nullptr) return;
  for (int attempt = 0; held == nullptr && attempt < 50; ++attempt) {
    xcb_connection_t* c = xcb_connect(nullptr, nullptr);
    if (xcb_connection_has_error(c) == 0) {
      held = c;
    } else {
      xcb_disconnect(c);
      usleep(100000);
    }
  }
}

inline QApplication& application() {
  holdDisplayConnection();
  static int argc = 1;
  static char name[] = "test_gui_results";
  static char* argv[] = {name, nullptr};
  static QApplication* app = [] {
    QApplication::setOrganizationName(QStringLiteral("MorphoSphereTests"));  // keeps the user's settings apart
    auto* created = new QApplication(argc, argv);
    QSettings().clear();  // every run starts from the defaults (layout, colour map, overlays)
    return created;
  }();
  return *app;
}

// The bundled sample with two groups (small meshes, so that the run takes seconds).
inline fs::path sampleProject(const std::string& name, int meshLevel = 4) {
  SampleOptions options;
  options.specimensPerGroup = 3;
  options.meshLevel = meshLevel;
  return writeSampleProject(scratch.fresh(name) / "sample", options).projectFile;
}

inline void saveGrab(QWidget& widget, const std::string& name) {
  QTest::qWait(150);  // queued work (the views framed again after a layout change) done, as a user would see it
  const QPixmap pixmap = widget.screen()->grabWindow(widget.winId());
  pixmap.save(QString::fromStdString((artefacts() / name).string()), "PNG");
}

// Waits (processing events) until `done` or `seconds` pass.
template <typename Done>
bool waitFor(Done done, double seconds) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > seconds * 1000) return false;
    QTest::qWait(20);
  }
  return true;
}

class ResultsGui : public ::testing::Test {
protected:
  void SetUp() override {
    holdDisplayConnection();
    const std::string reason = viz::renderingUnavailableReason();
    if (!reason.empty()) {
      const char* required = std::getenv("MORPHOSPHERE_REQUIRE_DISPLAY");
      if (required != nullptr && std::string(required) == "1") FAIL() << reason;
      GTEST_SKIP() << reason;
    }
    application();
    window_ = std::make_unique<MainWindow>(/*batch=*/true);
    window_->resize(1280, 720);
    controller_ = new ResultsController(*window_);
    controller_->setBatch(true);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  }
  void TearDown() override { window_.reset(); }

  // Runs the panel's analysis and waits for its end; returns the output folder ("" on failure).
  QString runToEnd(const fs::path& project, const fs::path& out, int level) {
    AnalysisPanel& panel = controller_->analysis();
    panel.setProjectFile(QString::fromStdString(project.string()));
    panel.setOutputFolder(QString::fromStdString(out.string()));
    panel.setSamplingLevel(level);
    QSignalSpy finished(&panel.run(), &AnalysisRun::finished);
    QSignalSpy failed(&panel.run(), &AnalysisRun::failed);
    window_->findChild<QAction*>(QStringLiteral("actionRunAnalysis"))->trigger();
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("runAnalysisButton")), Qt::LeftButton);
    bool grabbed = false;
    waitFor([&] {
      if (!grabbed && panel.findChild<QProgressBar*>() != nullptr && panel.findChild<QProgressBar*>()->value() > 300) {
        saveGrab(*window_, "run_progress.png");
        grabbed = true;
        panel.restartEventLoopGapMeasurement();  // the grab blocked the loop, not the run
      }
      return finished.count() + failed.count() > 0;
    }, 120);
    if (failed.count() > 0) ADD_FAILURE() << failed.front().front().toString().toStdString();
    std::printf("[ timing ] largest event-loop gap during the run: %.0f ms\n", panel.largestEventLoopGapMs());
    return finished.count() > 0 ? finished.front().front().toString() : QString();
  }

  std::unique_ptr<MainWindow> window_;
  ResultsController* controller_ = nullptr;
};

}  // namespace ms::test::results_gui
