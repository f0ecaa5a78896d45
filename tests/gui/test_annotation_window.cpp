// The real main window under a display (xvfb-run), driven by simulated mouse events: open the
// bundled sample, place a landmark by clicking where a known surface point shows, drag it, undo
// and redo, save and reopen, recover an edit after the program was killed (SIGKILL), and run the
// analysis from the window (the view of a surface: test_annotation_view.cpp).
// Screenshots of the annotation state go to <build>/test-artifacts/gui/.
#include <gtest/gtest.h>

#include <QApplication>
#include <QAction>
#include <QFile>
#include <QProcess>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "app/gui/main_window.h"
#include "app/gui/annotation/landmark_proposal.h"
#include "app/gui/results/analysis_panel.h"
#include "app/gui/results/results_controller.h"
#include "app/gui/results/results_window.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/pipeline/project_analysis.h"
#include "core/common/atomic_file.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"
#include "tests/gui/annotation_window_support.h"
#include "tests/render/require_display.h"

namespace {

namespace fs = std::filesystem;
using ms::gui::AnnotatedPoint;
using ms::gui::MainWindow;
using ms::gui::PointState;
using namespace ms::test::annotation;

// A window on the sample project (one specimen per group, coarse meshes), opened and shown.
struct OpenWindow {
  fs::path folder;
  std::unique_ptr<MainWindow> window;
};

OpenWindow openSample(const fs::path& folder, int specimensPerGroup = 1) {
  OpenWindow w;
  w.folder = folder;
  ms::SampleOptions options;
  options.specimensPerGroup = specimensPerGroup;
  options.meshLevel = 4;
  ms::writeSampleProject(folder / "sample", options);
  w.window = std::make_unique<MainWindow>(/*batch=*/true);
  w.window->resize(1280, 760);
  w.window->show();
  w.window->openFiles({QString::fromStdString((folder / "sample" / "project.json").string())});
  EXPECT_TRUE(waitFor([&] {
    return !w.window->tasks().busy() && w.window->document().specimens().count() == 2 * specimensPerGroup;
  }));
  EXPECT_TRUE(waitFor([&] { return w.window->scene().view().isAttached(); }));
  w.window->scene().refresh();
  return w;
}

constexpr int kVertex = 2;  // the sample's third landmark

// The pixel (logical) where a known point of the triangle under the view's centre shows.
struct Target {
  int triangle = -1;
  ms::Vec3 world;
  QPointF pixel;
};

Target targetNearCentre(MainWindow& window, double dx) {
  ms::viz::SceneView& view = window.scene().view();
  const auto hit = view.pick(window.scene().width() / 2.0 + dx, window.scene().height() / 2.0);
  Target t;
  if (!hit) return t;
  t.triangle = hit->point.triangle;
  const ms::TriangleMesh& mesh = *window.document().specimens().specimen(0).mesh;
  t.world = ms::evaluateSurfacePoint(mesh, {t.triangle, Eigen::Vector3d(0.25, 0.35, 0.40)});
  const auto display = view.worldToDisplay(t.world);
  if (display) t.pixel = QPointF(std::round(display->x()), std::round(display->y()));
  return t;
}

double distanceToTrianglePlane(const ms::TriangleMesh& mesh, int triangle, const ms::Vec3& p) {
  const ms::Triangle& tri = mesh.triangles[static_cast<size_t>(triangle)];
  const ms::Vec3 a = mesh.vertices[static_cast<size_t>(tri[0])], b = mesh.vertices[static_cast<size_t>(tri[1])],
                 c = mesh.vertices[static_cast<size_t>(tri[2])];
  return std::abs((p - a).dot((b - a).cross(c - a).normalized()));
}

// Deletes the vertex landmark of specimen 0, then clicks where a known point shows: the vertex is placed there.
AnnotatedPoint deleteAndPlaceByClick(MainWindow& window, Target& target, const std::string& screenshotBeforeClick = {}) {
  window.selectRow(0);
  window.selection().setLandmark(kVertex);
  window.annotation().deleteCurrent();
  EXPECT_EQ(window.document().points(0)[kVertex].state, PointState::Missing);
  EXPECT_EQ(window.annotationPanel().model().nextToPlace(), kVertex);
  EXPECT_TRUE(window.annotationPanel().cueText().contains(QStringLiteral("Next to place")));
  if (!screenshotBeforeClick.empty()) saveScreenshot(window, screenshotBeforeClick);
  target = targetNearCentre(window, 0.0);
  EXPECT_GE(target.triangle, 0);
  click(window.scene(), target.pixel);
  return window.document().points(0)[kVertex];
}

TEST(AnnotationWindow, PlaceDragUndoRedoSaveAndReopen) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratch("edit");
  application(folder / "home");
  OpenWindow w = openSample(folder);
  MainWindow& window = *w.window;
  const ms::TriangleMesh& mesh = *window.document().specimens().specimen(0).mesh;
  saveScreenshot(window, "annotation_opened.png");

  Target target;
  const AnnotatedPoint placed = deleteAndPlaceByClick(window, target, "annotation_next_to_place.png");
  ASSERT_EQ(placed.state, PointState::Placed);
  // On the clicked triangle, exactly on the surface, and where the click was (half a pixel of rounding).
  EXPECT_EQ(placed.surface.triangle, target.triangle);
  EXPECT_TRUE(ms::isValidSurfacePoint(mesh, placed.surface, 1e-12));
  EXPECT_LT(distanceToTrianglePlane(mesh, placed.surface.triangle, placed.position), 1e-6);
  EXPECT_LT((ms::evaluateSurfacePoint(mesh, placed.surface) - placed.position).norm(), 1e-9);
  const auto shown = window.scene().view().worldToDisplay(placed.position);
  ASSERT_TRUE(shown);
  EXPECT_LT(std::hypot(shown->x() - target.pixel.x(), shown->y() - target.pixel.y()), 0.75);
  EXPECT_NE(placed.surface.barycentric, Eigen::Vector3d(1, 0, 0));  // not snapped to a vertex
  // The next missing landmark is current: none is missing any more.
  EXPECT_EQ(window.selection().landmark(), -1);
  saveScreenshot(window, "annotation_placed.png");

  // Drag it 40 px to the right along the surface.
  const QPointF to = target.pixel + QPointF(40, 0);
  mouse(window.scene(), QEvent::MouseButtonPress, target.pixel, Qt::LeftButton);
  EXPECT_EQ(window.selection().landmark(), kVertex);
  for (int step = 1; step <= 4; ++step)
    mouse(window.scene(), QEvent::MouseMove, target.pixel + QPointF(10.0 * step, 0), Qt::LeftButton);
  mouse(window.scene(), QEvent::MouseButtonRelease, to, Qt::NoButton);
  const AnnotatedPoint moved = window.document().points(0)[kVertex];
  ASSERT_EQ(moved.state, PointState::Placed);
  const auto expected = window.scene().view().pick(to.x(), to.y());
  ASSERT_TRUE(expected);
  EXPECT_EQ(moved.surface.triangle, expected->point.triangle);
  EXPECT_LT((moved.position - expected->position).norm(), 1e-9);
  EXPECT_LT(distanceToTrianglePlane(mesh, moved.surface.triangle, moved.position), 1e-6);
  EXPECT_GT((moved.position - placed.position).norm(), 1.0);  // mm: it did move
  saveScreenshot(window, "annotation_dragged.png");

  // One undo step per edit: the drag, the placement, the deletion.
  QUndoStack& undo = window.undoStack();
  undo.undo();
  EXPECT_EQ(window.document().points(0)[kVertex], placed);
  undo.undo();
  EXPECT_EQ(window.document().points(0)[kVertex].state, PointState::Missing);
  undo.redo();
  undo.redo();
  EXPECT_EQ(window.document().points(0)[kVertex], moved);
  EXPECT_TRUE(window.document().isModified());

  // Save, reopen in a new window, and find the moved landmark (the file holds positions: the
  // reopened point is the closest surface point to them).
  const fs::path saved = folder / "sample" / "project.json";
  ASSERT_TRUE(window.saveTo(QString::fromStdString(saved.string())));
  EXPECT_FALSE(window.document().isModified());
  OpenWindow again;
  again.window = std::make_unique<MainWindow>(true);
  again.window->show();
  again.window->openFiles({QString::fromStdString(saved.string())});
  ASSERT_TRUE(waitFor([&] { return !again.window->tasks().busy() && again.window->document().specimens().count() == 2; }));
  const AnnotatedPoint reopened = again.window->document().points(0)[kVertex];
  ASSERT_EQ(reopened.state, PointState::Placed);
  EXPECT_LT((reopened.position - moved.position).norm(), 1e-9);
  EXPECT_EQ(reopened.surface.triangle, moved.surface.triangle);
  // Descriptions made it through as well.
  EXPECT_FALSE(again.window->document().landmarkTemplate().description(kVertex).empty());
}

// The child half of the kill test: places a landmark, waits for the recovery file, reports, waits to be killed.
TEST(AnnotationWindowChild, PlaceAndWaitToBeKilled) {
  const char* dir = std::getenv("MORPHOSPHERE_TEST_CHILD_DIR");
  if (dir == nullptr) GTEST_SKIP() << "run by AnnotationWindow.KilledMidEditIsRecovered";
  const fs::path folder = dir;
  application(folder / "home");
  OpenWindow w = openSample(folder);
  Target target;
  const AnnotatedPoint placed = deleteAndPlaceByClick(*w.window, target);
  ASSERT_EQ(placed.state, PointState::Placed);
  const QString recovery = w.window->autosave().currentFile();
  ASSERT_TRUE(waitFor([&] { return QFile::exists(recovery); }, 15000)) << recovery.toStdString();
  ms::writeTextFileAtomically(folder / "placed.txt",
                              std::to_string(placed.surface.triangle) + " " + std::to_string(placed.position.x()) + "\n");
  waitFor([] { return false; }, 60000);  // until killed
}

TEST(AnnotationWindow, KilledMidEditIsRecovered) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratch("kill");
  application(folder / "home");  // before the child starts: it inherits this scratch home
  QProcess child;
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert(QStringLiteral("MORPHOSPHERE_TEST_CHILD_DIR"), QString::fromStdString(folder.string()));
  child.setProcessEnvironment(environment);
  child.setProcessChannelMode(QProcess::ForwardedChannels);
  child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--gtest_filter=AnnotationWindowChild.*")});
  ASSERT_TRUE(child.waitForStarted());
  ASSERT_TRUE(waitFor([&] { return fs::exists(folder / "placed.txt") || child.state() == QProcess::NotRunning; }, 60000));
  ASSERT_TRUE(fs::exists(folder / "placed.txt")) << "the child ended before placing";
  child.kill();  // SIGKILL: no chance to clean up
  ASSERT_TRUE(child.waitForFinished());
  int triangle = -1;
  double x = 0;
  {
    std::istringstream in(ms::readWholeFile(folder / "placed.txt"));
    in >> triangle >> x;
  }

  const std::vector<ms::gui::Recovery> pending = ms::gui::pendingRecoveries();
  ASSERT_EQ(pending.size(), 1u);
  EXPECT_NE(pending[0].ownerProcess, QCoreApplication::applicationPid());  // the killed child's
  EXPECT_GE(pending[0].placedPoints, 7);
  auto window = std::make_unique<MainWindow>(true);
  window->show();
  window->recover(pending[0]);
  ASSERT_TRUE(waitFor([&] { return !window->tasks().busy() && window->document().specimens().count() == 2; }));
  const AnnotatedPoint recovered = window->document().points(0)[kVertex];
  ASSERT_EQ(recovered.state, PointState::Placed);
  EXPECT_EQ(recovered.surface.triangle, triangle);
  EXPECT_NEAR(recovered.position.x(), x, 1e-5);
  EXPECT_TRUE(window->document().isModified());  // recovered work still needs saving
  EXPECT_EQ(window->document().file(), (folder / "sample" / "project.json").lexically_normal());
  EXPECT_TRUE(ms::gui::pendingRecoveries().empty());  // taken over by this process
}

// Runs the analysis of the window's document (levels 3: seconds) and waits for its end.
std::shared_ptr<const ms::ProjectAnalysis> runFromWindow(ms::gui::AnalysisPanel& panel, MainWindow& window,
                                                         const fs::path& out) {
  const auto before = window.document().analysis();
  panel.setOutputFolder(QString::fromStdString(out.string()));
  panel.setSamplingLevel(3);
  panel.startRun();
  EXPECT_TRUE(waitFor([&] { return !panel.run().running(); }, 120000));
  QApplication::processEvents();
  std::printf("[ timing ] largest event-loop gap during the run: %.0f ms\n", panel.largestEventLoopGapMs());
  EXPECT_NE(window.document().analysis(), before) << "the run did not finish";
  return window.document().analysis();
}

// Run from the window: a landmark placed but not saved is the run's landmark. Then, with one
// specimen's landmarks removed (and so left out of the run), Propose puts its landmarks through
// the run's consistent parameterization near where they were.
TEST(AnnotationWindow, RunUsesUnsavedEditsAndProposesThroughTheSphere) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratch("run");
  application(folder / "home");
  OpenWindow w = openSample(folder, 2);
  MainWindow& window = *w.window;
  const ms::Project onDisk = ms::loadProject(folder / "sample" / "project.json");
  const auto fileLandmarks = ms::alignToTemplate(ms::readLandmarks(onDisk.specimens[0].landmarks), onDisk.landmarks, "file");

  // 1. Place specimen 0's vertex landmark elsewhere by a click, unsaved, and run.
  Target target;
  const AnnotatedPoint placed = deleteAndPlaceByClick(window, target);
  ASSERT_EQ(placed.state, PointState::Placed);
  ASSERT_TRUE(window.document().isModified());
  ASSERT_GT((placed.position - *fileLandmarks[kVertex]).norm(), 1.0);  // mm: not where the file has it
  // The program's own analysis dock (as main.cpp wires it), shown, at the size a 1366 x 768
  // screen gives the window on its first start.
  ms::gui::ResultsController results(window);
  results.setBatch(true);
  ms::gui::AnalysisPanel& panel = results.analysis();
  panel.setDocument(&window.document());
  window.resize(1256, 668);
  window.findChild<QAction*>(QStringLiteral("actionRunAnalysis"))->trigger();  // shows the dock
  waitFor([] { return false; }, 300);  // the relayout and its render are not the run's
  auto analysis = runFromWindow(panel, window, folder / "results_edit");
  ASSERT_TRUE(analysis);
  const ms::SpecimenResults& first = analysis->results().specimens[0];
  ASSERT_TRUE(first.corresponded());
  ASSERT_TRUE(first.input.landmarkPoints[kVertex]);
  EXPECT_EQ(first.input.landmarkPoints[kVertex]->triangle, placed.surface.triangle);
  EXPECT_LT((*first.input.landmarkPositions[kVertex] - placed.position).norm(), 1e-12);
  EXPECT_TRUE(fs::exists(folder / "results_edit" / "report.json"));
  EXPECT_TRUE(window.document().isModified());  // running saves nothing

  // 2. Back to the file's landmarks; specimen 3 loses all of its; run; propose for it.
  window.undoStack().undo();
  window.undoStack().undo();
  constexpr int kHeldOut = 3;
  const ms::gui::SpecimenPoints truth = window.document().points(kHeldOut);
  window.document().setPoints(kHeldOut, ms::gui::SpecimenPoints(truth.size()));
  analysis = runFromWindow(panel, window, folder / "results_held_out");
  ASSERT_TRUE(analysis);
  EXPECT_EQ(analysis->results().specimens.size(), 3u);  // the unannotated one left out
  window.selectRow(kHeldOut);
  QAction* propose = window.findChild<QAction*>(QStringLiteral("actionPropose"));
  ASSERT_NE(propose, nullptr);
  propose->trigger();
  ASSERT_TRUE(waitFor([&] { return !window.tasks().busy(); }, 60000));
  const ms::gui::SpecimenPoints proposed = window.document().points(kHeldOut);
  const ms::TriangleMesh& mesh = *window.document().specimens().specimen(kHeldOut).mesh;
  const double diagonal = ms::boundingBox(mesh).diagonal();
  // The rigid alignment alone (what Propose gives before any run), for comparison.
  const ms::gui::ProposalResult rigid =
      ms::gui::proposeByAlignment(*window.document().specimens().specimen(0).mesh, window.document().points(0), mesh);
  double worst = 0.0, sum = 0.0, rigidWorst = 0.0, rigidSum = 0.0;
  for (size_t j = 0; j < truth.size(); ++j) {
    ASSERT_EQ(proposed[j].state, PointState::Proposed) << j;
    EXPECT_TRUE(ms::isValidSurfacePoint(mesh, proposed[j].surface, 1e-9));
    const double error = (proposed[j].position - truth[j].position).norm() / diagonal;
    const double rigidError = (rigid.points[j].position - truth[j].position).norm() / diagonal;
    worst = std::max(worst, error);
    sum += error;
    rigidWorst = std::max(rigidWorst, rigidError);
    rigidSum += rigidError;
  }
  std::printf("[ proposal ] held-out specimen, error / bounding-box diagonal (%.1f mm): through the sphere mean %.4f "
              "max %.4f; rigid alignment alone mean %.4f max %.4f\n",
              diagonal, sum / truth.size(), worst, rigidSum / truth.size(), rigidWorst);
  EXPECT_LT(worst, 0.08);
  results.results().hide();  // it opened by itself after the run, over the main window
  waitFor([] { return false; }, 200);
  saveScreenshot(window, "annotation_proposed_after_run_1256x668.png");
}

}  // namespace
