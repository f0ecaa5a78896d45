// The analysis and results half of the desktop application, driven in process with QTest on the
// real widgets: run the pipeline on the bundled sample from the Analysis panel and wait for the
// end, move the morph slider and compare the shown surface with (1 − t)·from + t·to read from the
// results folder, export figures, cancel a run. Screenshots of each state go to
// <build>/test-artifacts/gui-results/ (look at them). Needs an X display (xvfb-run).
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/gui/main_window.h"
#include "app/gui/results/analysis_panel.h"
#include "app/gui/results/desktop_platform.h"
#include "app/gui/results/results_controller.h"
#include "app/gui/results/results_folder.h"
#include "app/gui/results/results_window.h"
#include "app/gui/results/run_report_rows.h"
#include "app/gui/scene_widget.h"
#include "core/io/mesh_io.h"
#include "core/sample/sample_project.h"
#include "tests/common/process_scratch.h"
#include "tests/render/require_display.h"

namespace {

namespace fs = std::filesystem;
using namespace ms;
using namespace ms::gui;

const ms::test::ProcessScratch scratch("ms_test_gui_results_");

fs::path artefacts() {
  const fs::path dir = fs::path(MORPHOSPHERE_BINARY_DIR) / "test-artifacts" / "gui-results";
  fs::create_directories(dir);
  return dir;
}

QApplication& application() {
  static int argc = 1;
  static char name[] = "test_gui_results";
  static char* argv[] = {name, nullptr};
  static QApplication* app = [] {
    QApplication::setOrganizationName(QStringLiteral("MorphoSphereTests"));  // keeps the user's settings apart
    return new QApplication(argc, argv);
  }();
  return *app;
}

// The bundled sample with two groups (small meshes, so that the run takes seconds).
fs::path sampleProject(const std::string& name, int meshLevel = 4) {
  SampleOptions options;
  options.specimensPerGroup = 3;
  options.meshLevel = meshLevel;
  return writeSampleProject(scratch.fresh(name) / "sample", options).projectFile;
}

void saveGrab(QWidget& widget, const std::string& name) {
  QApplication::processEvents();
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

TEST(DesktopPlatform, ForcesXcbOnlyOnAWaylandSessionWithoutTheUsersChoice) {
  EXPECT_TRUE(choosePlatform("wayland-0", "").forceXcb);
  EXPECT_FALSE(choosePlatform("wayland-0", "wayland").forceXcb);  // the user's choice wins
  EXPECT_FALSE(choosePlatform("", "").forceXcb);
  EXPECT_FALSE(choosePlatform("", "offscreen").forceXcb);
}

TEST(RunReportRows, ListsAnalysedFailedAndSkippedSpecimensWithTheirNumbers) {
  const nlohmann::json report = {
      {"format", "morphosphere-run-report"},
      {"specimens",
       {{{"id", "a1"},
         {"group", "A"},
         {"lddmm", {{"mesh_landmark_residual_rad", 0.002}}},
         {"folds", {{"folded_triangles", 0}}},
         {"conformal", {{"angle_distortion_mean_deg", 1.5}, {"area_distortion", 0.25}}},
         {"seconds", {{"conformal_map", 1.0}, {"lddmm", 0.5}}}}}},
      {"failed", {{{"id", "b2"}, {"stage", "lddmm"}, {"message", "the shooting did not converge"}}}},
      {"skipped", {{{"id", "c3"}, {"reasons", {"not genus 0."}}}}}};
  const auto rows = runReportRows(report);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].id, "a1");
  EXPECT_DOUBLE_EQ(*rows[0].landmarkErrorRad, 0.002);
  EXPECT_EQ(*rows[0].foldedTriangles, 0);
  EXPECT_DOUBLE_EQ(*rows[0].seconds, 1.5);
  EXPECT_EQ(rows[1].status, "failed (lddmm)");
  EXPECT_EQ(rows[1].message, "the shooting did not converge");
  EXPECT_EQ(rows[2].status, "skipped");
  EXPECT_THROW(runReportRows(nlohmann::json::object()), InvalidInputError);
}

class ResultsGui : public ::testing::Test {
protected:
  void SetUp() override {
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

TEST_F(ResultsGui, RunsTheSampleMorphsAndExports) {
  const fs::path out = scratch.fresh("run") / "results";
  fs::remove_all(out);
  const QString folder = runToEnd(sampleProject("run_sample"), out, 3);
  ASSERT_FALSE(folder.isEmpty());
  EXPECT_TRUE(fs::exists(out / "report.json"));

  // The run report table: one row per specimen, every one analysed, no folds.
  auto* table = controller_->analysis().findChild<QTableWidget*>(QStringLiteral("runReportTable"));
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rowCount(), 6);
  for (int r = 0; r < 6; ++r) {
    EXPECT_EQ(table->item(r, 2)->text(), QStringLiteral("analysed"));
    EXPECT_EQ(table->item(r, 4)->text(), QStringLiteral("0"));
  }

  // The results opened by themselves; the morph slider moves the shown surface to (1 − t)·from + t·to.
  ResultsWindow& results = controller_->results();
  ASSERT_TRUE(results.hasResults());
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&results));
  const ResultsFolder& f = results.model()->folder();
  ASSERT_TRUE(f.compareFrom.has_value());
  const TriangleMesh from = readMesh(f.meanMesh(*f.compareFrom));
  const TriangleMesh to = readMesh(f.meanMesh(*f.compareTo));
  auto* slider = results.findChild<QSlider*>(QStringLiteral("morphSlider"));
  ASSERT_NE(slider, nullptr);
  for (int value : {0, 300, 1000}) {
    slider->setValue(value);
    const double t = value / 1000.0;
    const std::vector<Vec3>& shown = results.shownPositions();
    ASSERT_EQ(shown.size(), from.vertices.size());
    double worst = 0.0, moved = 0.0;
    for (std::size_t i = 0; i < shown.size(); ++i) {
      worst = std::max(worst, (shown[i] - ((1.0 - t) * from.vertices[i] + t * to.vertices[i])).norm());
      moved = std::max(moved, (shown[i] - from.vertices[i]).norm());
    }
    EXPECT_LT(worst, 1e-12) << "t = " << t;
    if (value > 0) {
      EXPECT_GT(moved, 1e-4) << "t = " << t << ": the surface did not move";
    }
    if (value == 300) saveGrab(results, "morph_t030.png");
  }
  saveGrab(results, "map_normal_displacement.png");

  // A PNG figure at exactly the size asked, with the surface on it.
  FigureRequest png;
  png.path = QString::fromStdString((out.parent_path() / "figure.png").string());
  png.width = 640;
  png.height = 480;
  results.exportFigure(png);
  const QImage image(png.path);
  ASSERT_EQ(image.width(), 640);
  ASSERT_EQ(image.height(), 480);
  const QRgb corner = image.pixel(0, 0);
  int different = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) different += image.pixel(x, y) != corner ? 1 : 0;
  EXPECT_GT(different, 640 * 480 / 20) << "the figure shows almost nothing but background";

  // Data exports: the scores table as the run wrote it, the shown surface as PLY.
  const fs::path csv = out.parent_path() / "scores.csv";
  results.exportScoresCsv(QString::fromStdString(csv.string()));
  std::ifstream a(csv), b(out / "pca" / "scores.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  const fs::path ply = out.parent_path() / "shown.ply";
  results.exportShownSurfacePly(QString::fromStdString(ply.string()));
  EXPECT_EQ(readMesh(ply).vertices.size(), results.shownPositions().size());
}

TEST_F(ResultsGui, CancelStopsWithinASecondAndLeavesNoOutputFolder) {
  const fs::path out = scratch.fresh("cancel") / "results";
  fs::remove_all(out);
  AnalysisPanel& panel = controller_->analysis();
  panel.setProjectFile(QString::fromStdString(sampleProject("cancel_sample", 5).string()));
  panel.setOutputFolder(QString::fromStdString(out.string()));
  panel.setSamplingLevel(6);
  QSignalSpy cancelled(&panel.run(), &AnalysisRun::cancelled);
  QSignalSpy ended(&panel.run(), &AnalysisRun::finished);
  QSignalSpy progressed(&panel.run(), &AnalysisRun::progressed);
  panel.startRun();
  // Cancel inside the mapping, where the work is.
  ASSERT_TRUE(waitFor([&] { return !progressed.isEmpty() && progressed.back().front().toDouble() > 0.15; }, 60));
  QElapsedTimer clock;
  clock.start();
  QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("cancelAnalysisButton")), Qt::LeftButton);
  ASSERT_TRUE(waitFor([&] { return !cancelled.isEmpty() || !ended.isEmpty(); }, 30));
  const double seconds = clock.elapsed() / 1000.0;
  std::printf("[ timing ] cancel to stopped: %.3f s (worker: %.3f s)\n", seconds, panel.run().lastCancelSeconds().value_or(-1));
  EXPECT_EQ(cancelled.count(), 1);
  EXPECT_LT(seconds, 1.0);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".results.incomplete"), std::string::npos) << entry.path();
}

}  // namespace
