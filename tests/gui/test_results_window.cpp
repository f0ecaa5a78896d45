// The analysis and results half of the desktop application, driven in process with QTest on the
// real widgets: run the pipeline on the bundled sample from the Analysis panel and wait for the
// end, move the morph slider and compare the shown surface with (1 − t)·from + t·to read from the
// results folder, export figures, cancel a run. Screenshots of each state go to
// <build>/test-artifacts/gui-results/ (look at them). Needs an X display (xvfb-run).
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QFile>
#include <QXmlStreamReader>
#include <QElapsedTimer>
#include <QImage>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <xcb/xcb.h>

#include "app/gui/main_window.h"
#include "app/gui/results/analysis_panel.h"
#include "app/gui/results/desktop_platform.h"
#include "app/gui/results/pca_scatter_widget.h"
#include "app/gui/results/results_controller.h"
#include "app/gui/results/results_folder.h"
#include "app/gui/results/results_window.h"
#include "app/gui/results/run_report_rows.h"
#include "app/gui/scene_widget.h"
#include "core/io/mesh_io.h"
#include "core/mesh/icosphere.h"
#include "core/topology/topology_check.h"
#include "viz/io/mesh_loader.h"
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

// Xvfb resets itself when its last client disconnects, and refuses connections while it does: the
// previous test program's exit can make this one's QApplication fail to connect (qFatal). One
// connection, opened with retries and held for the program's life, waits the reset out and keeps
// the server from resetting under the tests.
void holdDisplayConnection() {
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

QApplication& application() {
  holdDisplayConnection();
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

TEST(PcaScatterModel, FindsTheNearestPointWithinTheRadiusAndNoneOutside) {
  PcaScores scores;
  scores.ids = {"a", "b", "c"};
  scores.groups = {"A", "A", "B"};
  scores.scores = {{-1.0, 0.5}, {0.0, -1.0}, {2.0, 1.0}};
  scores.percent = {60.0, 30.0};
  PcaScatterModel model(scores);
  const PlotFrame frame{10, 10, 200, 100};
  EXPECT_EQ(model.groups().size(), 2u);
  EXPECT_EQ(model.axisTitle(true), "PC1 (60.0 %)");
  for (int i = 0; i < 3; ++i) {
    const Vec2 p = model.toPixel(i, frame);
    EXPECT_GT(p.x(), frame.left);  // inside the frame, padded
    EXPECT_LT(p.x(), frame.left + frame.width);
    EXPECT_EQ(model.pointAt(p.x() + 3, p.y() - 2, frame, 8.0), std::optional<int>(i));
  }
  // y grows upwards on screen: c (PC2 = 1) is above b (PC2 = -1).
  EXPECT_LT(model.toPixel(2, frame).y(), model.toPixel(1, frame).y());
  EXPECT_FALSE(model.pointAt(frame.left + frame.width - 1, frame.top + frame.height - 1, frame, 3.0).has_value());
  EXPECT_THROW(model.setComponents(0, 2), InvalidInputError);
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

  // The grid and LOD overlays follow the morph (viz/views objects, updated in place).
  results.findChild<QCheckBox*>(QStringLiteral("resultsGrid"))->setChecked(true);
  results.findChild<QCheckBox*>(QStringLiteral("resultsLod"))->setChecked(true);
  slider->setValue(600);
  saveGrab(results, "morph_grid_lod.png");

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

  // An SVG figure: well-formed XML whose text elements hold the scalar bar's title as text.
  FigureRequest svg = png;
  svg.path = QString::fromStdString((out.parent_path() / "figure.svg").string());
  svg.format = QStringLiteral("svg");
  results.exportFigure(svg);
  QFile file(svg.path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&file);
  QString texts;
  while (!xml.atEnd()) {
    if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QStringLiteral("text"))
      texts += xml.readElementText(QXmlStreamReader::IncludeChildElements) + QLatin1Char('|');
  }
  EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
  EXPECT_TRUE(texts.contains(QStringLiteral("Normal displacement"))) << texts.toStdString();

  // The TPS morph beside: the same t, and the cameras follow each other.
  auto* tps = results.findChild<QCheckBox*>(QStringLiteral("tpsBeside"));
  ASSERT_NE(tps, nullptr);
  tps->setChecked(true);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&results.tpsView()));
  QTest::mousePress(&results.mainView(), Qt::LeftButton, {}, QPoint(100, 100));
  QTest::mouseMove(&results.mainView(), QPoint(180, 130));
  QTest::mouseRelease(&results.mainView(), Qt::LeftButton, {}, QPoint(180, 130));
  QTest::qWait(50);
  const viz::CameraPose mainCamera = results.mainView().view().camera(), tpsCamera = results.tpsView().view().camera();
  EXPECT_LT((mainCamera.position - tpsCamera.position).norm(), 1e-12);
  EXPECT_LT((mainCamera.viewUp - tpsCamera.viewUp).norm(), 1e-12);
  saveGrab(results, "morph_and_tps.png");

  // The PCA panel: a click on a specimen's point shows that specimen's remesh.
  PcaScatterPanel& pca = results.pcaPanel();
  ASSERT_NE(pca.model(), nullptr);
  ASSERT_EQ(pca.model()->scores().ids.size(), 6u);
  const int clicked = 4;
  const Vec2 at = pca.model()->toPixel(clicked, pca.plot().frame());
  QTest::mouseClick(&pca.plot(), Qt::LeftButton, {}, QPoint(static_cast<int>(std::lround(at.x())), static_cast<int>(std::lround(at.y()))));
  const std::string id = pca.model()->scores().ids[clicked];
  const TriangleMesh remesh = readMesh(f.remesh(id));
  ASSERT_EQ(results.shownPositions().size(), remesh.vertices.size());
  double off = 0.0;
  for (std::size_t i = 0; i < remesh.vertices.size(); ++i) off = std::max(off, (results.shownPositions()[i] - remesh.vertices[i]).norm());
  EXPECT_EQ(off, 0.0) << "the clicked point's specimen " << id << " is not the one shown";
  saveGrab(results, "pca_specimen.png");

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

// Not a timing assertion: the frame rate of the morph slider on a level-7 surface (163,842
// vertices), as a user drags it: positions from core, points and normals rewritten in place, render.
TEST_F(ResultsGui, ReportsTheMorphFrameRateOnALevel7Surface) {
  const fs::path out = scratch.fresh("level7") / "results";
  fs::remove_all(out);
  ASSERT_FALSE(runToEnd(sampleProject("level7_sample"), out, 7).isEmpty());
  ResultsWindow& results = controller_->results();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&results));
  ASSERT_EQ(results.shownPositions().size(), 163842u);
  auto* slider = results.findChild<QSlider*>(QStringLiteral("morphSlider"));
  std::vector<double> frames, updates, renders;
  for (int i = 1; i <= 7; ++i) {
    QElapsedTimer clock;
    clock.start();
    slider->setValue((i * 37) % 1001);  // the slider's change shows the frame synchronously
    frames.push_back(clock.nsecsElapsed() * 1e-6);
    updates.push_back(results.lastUpdateMs());
    renders.push_back(results.lastRenderMs());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("[ timing ] morph frame on a level-7 surface (327,680 triangles), median of %zu: %.1f ms (%.1f fps); "
              "positions + in-place update %.1f ms, render %.1f ms\n",
              frames.size(), median(frames), 1000.0 / median(frames), median(updates), median(renders));
  saveGrab(results, "morph_level7.png");
}

// Not a timing assertion: how long a 1,310,720-triangle mesh (icosphere level 8) takes from
// File > Open to the surface on screen, and its phases measured separately (read, topology check,
// upload + first render).
TEST_F(ResultsGui, ReportsTheOpenTimeOfAMillionTriangleMesh) {
  const fs::path mesh = scratch.fresh("big") / "level8.ply";
  writePly(mesh, makeIcosphere(8));
  QElapsedTimer clock;
  clock.start();
  window_->openFiles({QString::fromStdString(mesh.string())});
  ASSERT_TRUE(waitFor([&] { return window_->scene().view().surfaceCount() > 0; }, 60));
  const double shown = clock.nsecsElapsed() * 1e-9;
  EXPECT_EQ(window_->specimens().specimen(0).mesh->triangleCount(), 1310720);

  clock.restart();
  const TriangleMesh read = viz::loadMesh(mesh);
  const double reading = clock.nsecsElapsed() * 1e-9;
  clock.restart();
  const TopologyReport report = checkTopology(read);
  const double checking = clock.nsecsElapsed() * 1e-9;
  viz::SceneView& view = window_->scene().view();
  view.clear();
  clock.restart();
  view.addSurface(read);
  window_->scene().refresh();
  const double upload = clock.nsecsElapsed() * 1e-9;
  std::printf("[ timing ] 1,310,720 triangles: open to shown %.2f s; read %.2f s, topology check %.2f s, upload + "
              "first render %.2f s\n",
              shown, reading, checking, upload);
  EXPECT_EQ(report.genus, std::optional<int>(0));
  saveGrab(*window_, "open_level8.png");
}

}  // namespace
