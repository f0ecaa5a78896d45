// The annotation window's view of a surface: Colour By and Show Edges in place (with the refit
// that keeps the colour bar's side free), and a 1,310,720-triangle mesh opened, drawn and turned
// (its stand-in while the camera moves). Screenshots go to <build>/test-artifacts/gui/.
#include <gtest/gtest.h>

#include <QAbstractItemModel>
#include <QAction>
#include <QElapsedTimer>
#include <QMenu>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/gui/main_window.h"
#include "core/io/mesh_io.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/surface_point.h"
#include "core/topology/topology_check.h"
#include "tests/common/sanitizers.h"
#include "tests/gui/annotation_window_support.h"
#include "tests/render/require_display.h"
#include "viz/io/mesh_loader.h"

namespace {

namespace fs = std::filesystem;
using ms::gui::MainWindow;
using namespace ms::test::annotation;

// View > Colour By and Show Edges change the shown surface in place; the menu's check follows a
// colour set from elsewhere (the Prepare dialog, --color-by).
TEST(AnnotationWindow, ColourByAndEdgesChangeTheShownSurface) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratch("colour");
  application(folder / "home");
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  ms::VertexAttributes attributes;
  ms::ScalarField height{"height", {}};
  for (const ms::Vec3& v : sphere.vertices) height.values.push_back(v.z() + 1.0);
  attributes.scalars.push_back(height);
  ms::writePly(folder / "field.ply", sphere, attributes);
  MainWindow window(true);
  window.resize(1000, 700);
  window.show();
  ASSERT_TRUE(waitFor([&] { return window.scene().view().isAttached(); }));
  window.openFiles({QString::fromStdString((folder / "field.ply").string())});
  ASSERT_TRUE(waitFor([&] { return window.scene().view().surfaceCount() > 0; }));
  ASSERT_TRUE(waitFor([&] { return !window.tasks().busy(); }));
  // Mean red and blue of the middle of the sphere as the view shows it (the fit may move it left of
  // the view's middle, to keep the colour bar's side free).
  const auto middle = [&] {
    ms::viz::SceneView& view = window.scene().view();
    const double ratio = window.scene().devicePixelRatioF();
    const int viewWidth = static_cast<int>(std::lround(window.scene().width() * ratio));
    const int viewHeight = static_cast<int>(std::lround(window.scene().height() * ratio));
    const ms::viz::RgbImage image = view.renderImage(viewWidth, viewHeight);
    const auto centre = view.worldToDisplay(ms::Vec3::Zero());
    EXPECT_TRUE(centre.has_value());
    const int cx = static_cast<int>(centre.value_or(ms::Vec2(viewWidth / 2.0, viewHeight / 2.0)).x() * ratio);
    const int cy = static_cast<int>(centre.value_or(ms::Vec2(viewWidth / 2.0, viewHeight / 2.0)).y() * ratio);
    double red = 0.0, blue = 0.0;
    for (int y = cy - 15; y < cy + 15; ++y) {
      for (int x = cx - 15; x < cx + 15; ++x) {
        red += image.at(x, y)[0];
        blue += image.at(x, y)[2];
      }
    }
    return std::make_pair(red / 900.0, blue / 900.0);
  };
  QMenu* colourBy = nullptr;
  for (QMenu* menu : window.findChildren<QMenu*>())
    if (menu->title() == QStringLiteral("&Colour By")) colourBy = menu;
  ASSERT_NE(colourBy, nullptr);
  const auto entry = [&](const QString& text) -> QAction* {  // of the menu as it is now
    for (QAction* action : colourBy->actions())
      if (action->text() == text) return action;
    return nullptr;
  };
  QAction* heightEntry = entry(QStringLiteral("height"));
  ASSERT_NE(heightEntry, nullptr) << "the field is offered under View > Colour By";
  window.specimenView().setStandardView(ms::viz::StandardView::PlusX);  // the equator (height 1) in the middle
  const auto [solidRed, solidBlue] = middle();
  EXPECT_GT(solidRed, solidBlue) << "the solid surface is a warm grey";
  EXPECT_EQ(window.scene().view().camera().windowCentre.x(), 0.0) << "no colour bar: the sphere is centred";
  heightEntry->trigger();
  const auto [fieldRed, fieldBlue] = middle();
  EXPECT_GT(fieldBlue, fieldRed + 40) << "the middle of the height field (z = 0) is viridis teal";
  EXPECT_GT(window.scene().view().camera().windowCentre.x(), 0.05)
      << "the standard view is fitted again, left of the colour bar, in this narrow view";
  saveScreenshot(window, "annotation_colour_by_height.png");
  window.specimenView().setShowEdges(true);
  EXPECT_LT(middle().second, fieldBlue - 20) << "edges darken the coloured surface";
  saveScreenshot(window, "annotation_colour_by_height_edges.png");
  window.specimenView().setShowEdges(false);
  EXPECT_NEAR(middle().second, fieldBlue, 1.0);
  window.setColorBy("");
  EXPECT_NEAR(middle().first, solidRed, 1.0);
  EXPECT_EQ(window.scene().view().camera().windowCentre.x(), 0.0) << "the bar gone, the sphere is centred again";
  EXPECT_EQ(window.scene().view().surfaceCount(), 1);
  ASSERT_NE(entry(QStringLiteral("Solid Colour")), nullptr);
  EXPECT_TRUE(entry(QStringLiteral("Solid Colour"))->isChecked()) << "the menu's check follows the colour";
  EXPECT_FALSE(entry(QStringLiteral("height"))->isChecked());
  fs::remove_all(folder);
}

// Not a timing assertion: a 1,310,720-triangle surface (icosphere level 8) from File > Open to the
// surface on screen and to its topology check's report, and the largest gap of the event loop
// meanwhile (a 10 ms heartbeat); then the phases alone (read, check, upload + first render), edges
// on and off, and a camera drag over it. Medians of three.
TEST(AnnotationWindow, ReportsTheOpenTimeOfAMillionTriangleMesh) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratch("big");
  application(folder / "home");
  const fs::path file = folder / "level8.ply";
  ms::writePly(file, ms::makeIcosphere(8));
  auto window = std::make_unique<MainWindow>(true);
  window->resize(1256, 668);
  window->show();
  ASSERT_TRUE(waitFor([&] { return window->scene().view().isAttached(); }));
  std::vector<double> shown, checked, gaps, reading, checking, uploading, readInWindow, applyInWindow, firstPicks;
  // Under AddressSanitizer the times mean nothing: one pass checks the code paths.
  const int runs = ms::test::underAddressSanitizer() ? 1 : 3;
  for (int run = 0; run < runs; ++run) {
    window->newProject();
    QApplication::processEvents();
    QElapsedTimer clock, beat;
    double gap = 0.0;
    QTimer heartbeat;
    heartbeat.setInterval(10);
    QObject::connect(&heartbeat, &QTimer::timeout, [&] {
      gap = std::max(gap, beat.nsecsElapsed() * 1e-6);
      beat.restart();
    });
    // In the window's own flow: the read job's result reaches the document (rows inserted), then
    // the GUI thread adds, uploads and draws it; the job ends after that (finished).
    double checkStarted = -1.0, readApplied = -1.0;
    const auto onStarted = QObject::connect(&window->specimens(), &QAbstractItemModel::rowsAboutToBeInserted, [&] {
      if (checkStarted < 0) checkStarted = clock.nsecsElapsed() * 1e-9;
    });
    const auto onFinished = QObject::connect(&window->tasks(), &ms::gui::TaskRunner::finished, [&] {
      if (readApplied < 0) readApplied = clock.nsecsElapsed() * 1e-9;
    });
    clock.start();
    beat.start();
    heartbeat.start();
    window->openFiles({QString::fromStdString(file.string())});
    ASSERT_TRUE(waitFor([&] { return window->scene().view().surfaceCount() > 0; }, 60000));
    shown.push_back(clock.nsecsElapsed() * 1e-9);
    ASSERT_TRUE(waitFor([&] { return window->specimens().count() == 1 && window->specimens().specimen(0).report.has_value(); }, 60000));
    checked.push_back(clock.nsecsElapsed() * 1e-9);
    heartbeat.stop();
    QObject::disconnect(onStarted);
    QObject::disconnect(onFinished);
    gaps.push_back(gap);
    readInWindow.push_back(checkStarted);
    applyInWindow.push_back(readApplied - checkStarted);
    EXPECT_TRUE(window->specimens().specimen(0).report->validGenus0);
    EXPECT_EQ(window->specimens().specimen(0).mesh->triangleCount(), 1310720);
    ASSERT_TRUE(waitFor([&] { return !window->tasks().busy(); }));
    // The first click after the open: the pick tree came ready with the surface, built by the read job.
    clock.restart();
    const auto hit = window->scene().view().pick(window->scene().width() / 2.0, window->scene().height() / 2.0);
    firstPicks.push_back(clock.nsecsElapsed() * 1e-9);
    ASSERT_TRUE(hit);
    EXPECT_LT((ms::evaluateSurfacePoint(*window->specimens().specimen(0).mesh, hit->point) - hit->position).norm(), 1e-9);

    clock.restart();
    const ms::TriangleMesh read = ms::viz::loadMesh(file);
    reading.push_back(clock.nsecsElapsed() * 1e-9);
    clock.restart();
    const ms::TopologyReport report = ms::checkTopology(read);
    checking.push_back(clock.nsecsElapsed() * 1e-9);
    ms::viz::SceneView& view = window->scene().view();
    view.clear();
    clock.restart();
    view.addSurface(read);
    window->scene().refresh();
    uploading.push_back(clock.nsecsElapsed() * 1e-9);
  }
  // Edges on and off change the shown surface in place: drawn again, not added and uploaded again.
  const auto meanBrightness = [&] {
    const ms::viz::RgbImage image = window->scene().view().renderImage(200, 150);
    double sum = 0.0;
    for (int y = 50; y < 100; ++y)
      for (int x = 75; x < 125; ++x) sum += image.at(x, y)[0] + image.at(x, y)[1] + image.at(x, y)[2];
    return sum / (3 * 50 * 50);
  };
  window->specimenView().show(/*fitCamera=*/true);  // prepared on a worker thread (below)
  ASSERT_TRUE(waitFor([&] { return window->scene().view().surfaceCount() > 0; }, 60000));
  const double solid = meanBrightness();
  QElapsedTimer clock;
  clock.start();
  window->specimenView().setShowEdges(true);
  const double edgesOn = clock.nsecsElapsed() * 1e-9;
  EXPECT_LT(meanBrightness(), 0.8 * solid) << "edges drawn over the surface darken its middle";
  clock.restart();
  window->specimenView().setShowEdges(false);
  const double edgesOff = clock.nsecsElapsed() * 1e-9;
  EXPECT_NEAR(meanBrightness(), solid, 1.0);
  EXPECT_EQ(window->scene().view().surfaceCount(), 1);
  // The surface shown anew: the largest event-loop gap (a 10 ms heartbeat) from the show until a
  // frame has drawn the whole surface, and that time.
  const auto showAnew = [&](bool expectPreparing, double& gap, double& seconds) {
    gap = 0.0;
    QElapsedTimer beat, since;
    QTimer heartbeat;
    heartbeat.setInterval(10);
    QObject::connect(&heartbeat, &QTimer::timeout, [&] {
      gap = std::max(gap, beat.nsecsElapsed() * 1e-6);
      beat.restart();
    });
    since.start();
    beat.start();
    heartbeat.start();
    window->specimenView().show(/*fitCamera=*/false);
    EXPECT_EQ(window->specimenView().preparing(), expectPreparing);
    if (expectPreparing) {
      EXPECT_EQ(window->scene().view().surfaceCount(), 0) << "nothing drawn until the preparation ends";
      saveScreenshot(*window, "open_level8_preparing.png");  // what the user sees meanwhile
    }
    ASSERT_TRUE(waitFor([&] { return window->scene().view().lastDrawnSurfaceTriangles() == 1310720u; }, 60000))
        << "shown and drawn";
    seconds = since.nsecsElapsed() * 1e-9;
    QElapsedTimer after;  // a few more beats: the gap of the frame that drew it ends with the next one
    after.start();
    while (after.elapsed() < 50) QApplication::processEvents(QEventLoop::AllEvents, 5);
    heartbeat.stop();
    EXPECT_FALSE(window->specimenView().preparing());
  };
  // Nothing prepared or kept for it (here: the view cleared behind the window's back; for a user:
  // a second large specimen of a project): prepared on a worker thread, the window answering
  // meanwhile; its first pick finds the pick tree made there.
  window->scene().view().clear();
  double rebuilt = 0.0, shownAgainGap = 0.0;
  showAnew(/*expectPreparing=*/true, shownAgainGap, rebuilt);
  clock.restart();
  const auto again = window->scene().view().pick(window->scene().width() / 2.0, window->scene().height() / 2.0);
  const double firstPickAgain = clock.nsecsElapsed() * 1e-9;
  ASSERT_TRUE(again);
  EXPECT_LT((ms::evaluateSurfacePoint(*window->specimens().specimen(0).mesh, again->point) - again->position).norm(), 1e-9);
  // Shown anew once more (as on coming back to this specimen): the surface shown last was kept
  // with its pick tree and stand-in, so only the upload and the frame remain.
  double returned = 0.0, returnedGap = 0.0;
  showAnew(/*expectPreparing=*/false, returnedGap, returned);
  clock.restart();
  ASSERT_TRUE(window->scene().view().pick(window->scene().width() / 2.0, window->scene().height() / 2.0));
  const double firstPickReturned = clock.nsecsElapsed() * 1e-9;
  // A camera drag across the view: every frame of it draws the surface's stand-in (the first one
  // builds it), the release draws it whole again.
  ms::gui::SceneWidget& scene = window->scene();
  const QPointF start(scene.width() * 0.3, scene.height() * 0.5);
  mouse(scene, QEvent::MouseButtonPress, start, Qt::LeftButton);
  std::vector<double> dragFrames;
  for (int step = 1; step <= 8; ++step) {
    clock.restart();
    mouse(scene, QEvent::MouseMove, start + QPointF(12.0 * step, 3.0 * step), Qt::LeftButton);
    dragFrames.push_back(clock.nsecsElapsed() * 1e-9);
    EXPECT_LT(scene.view().lastDrawnSurfaceTriangles(), 400000u) << "drag frame " << step << " draws the stand-in";
  }
  saveScreenshot(*window, "open_level8_mid_drag.png");
  clock.restart();
  mouse(scene, QEvent::MouseButtonRelease, start + QPointF(96.0, 24.0), Qt::NoButton);
  const double releaseFrame = clock.nsecsElapsed() * 1e-9;
  EXPECT_EQ(scene.view().lastDrawnSurfaceTriangles(), 1310720u) << "the release draws the whole surface";
  EXPECT_FALSE(scene.view().interacting());
  const double firstDragFrame = dragFrames.front();
  dragFrames.erase(dragFrames.begin());
  std::printf("[ timing ] 1,310,720 triangles, medians of %d: open to shown %.2f s (read job, the view prepared in it, "
              "%.2f s, then on the GUI thread add + upload + first render %.2f s), to checked %.2f s, largest event-loop "
              "gap %.0f ms, first pick %.1f ms; alone: read %.2f s, topology check %.2f s, add + upload + first render %.2f s\n",
              runs, median(shown), median(readInWindow), median(applyInWindow), median(checked), median(gaps),
              1e3 * median(firstPicks), median(reading), median(checking), median(uploading));
  std::printf("[ timing ] edges on %.0f ms, off %.0f ms (in place); the surface shown anew (prepared on a worker "
              "thread) %.0f ms, largest event-loop gap meanwhile %.0f ms, its first pick %.1f ms; shown anew from the "
              "kept surface %.0f ms, largest gap %.0f ms, first pick %.1f ms\n",
              1e3 * edgesOn, 1e3 * edgesOff, 1e3 * rebuilt, shownAgainGap, 1e3 * firstPickAgain, 1e3 * returned,
              returnedGap, 1e3 * firstPickReturned);
  std::printf("[ timing ] camera drag: first frame (stand-in built) %.0f ms, then median %.0f ms per frame; release "
              "(whole) %.0f ms\n",
              1e3 * firstDragFrame, 1e3 * median(dragFrames), 1e3 * releaseFrame);
  saveScreenshot(*window, "open_level8.png");
}

// A large specimen that its read job did not prepare (the second one opened, or one shown again
// after another large one) is prepared on a worker thread: the view is empty until it comes, it
// comes fitted and pickable, and one that comes after the user moved on is not shown. The large
// surface shown last is kept: coming back to its specimen needs no preparation.
TEST(AnnotationWindow, ALargeSpecimenShownAgainIsPreparedOffTheWindowThread) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratch("prepare_ahead");
  application(folder / "home");
  ms::writePly(folder / "unit.ply", ms::makeIcosphere(5));  // 20,480 triangles, radius 1
  ms::TriangleMesh twice = ms::makeIcosphere(5);           // the same, radius 2
  for (ms::Vec3& v : twice.vertices) v *= 2.0;
  ms::writePly(folder / "twice.ply", twice);
  ms::TriangleMesh small = ms::makeIcosphere(3);  // 1,280 triangles, away from the origin
  for (ms::Vec3& v : small.vertices) v = 3.0 * v + ms::Vec3(40.0, 0.0, 0.0);
  ms::writePly(folder / "small.ply", small);
  MainWindow window(true);
  window.resize(1000, 700);
  window.show();
  ASSERT_TRUE(waitFor([&] { return window.scene().view().isAttached(); }));
  ms::gui::SpecimenView& specimenView = window.specimenView();
  specimenView.setPreparationAheadMinimum(10000);
  window.openFiles({QString::fromStdString((folder / "unit.ply").string()), QString::fromStdString((folder / "small.ply").string()),
                    QString::fromStdString((folder / "twice.ply").string())});
  ASSERT_TRUE(waitFor([&] { return window.specimens().count() == 3 && window.scene().view().surfaceCount() > 0; }));
  ASSERT_TRUE(waitFor([&] { return !window.tasks().busy(); }));
  // The radius under the view's middle (0: nothing there), from a pick that lies on its triangle.
  const auto radiusInTheMiddle = [&](int row) {
    const auto hit = window.scene().view().pick(window.scene().width() / 2.0, window.scene().height() / 2.0);
    if (!hit) return 0.0;
    EXPECT_LT((ms::evaluateSurfacePoint(*window.specimens().specimen(row).mesh, hit->point) - hit->position).norm(), 1e-9);
    return hit->position.norm();
  };
  const auto shownTriangles = [&]() -> std::size_t {
    ms::viz::SceneView& view = window.scene().view();
    if (view.surfaceCount() == 0) return 0;
    view.renderImage(64, 48);
    return view.lastDrawnSurfaceTriangles();
  };
  EXPECT_FALSE(specimenView.preparing()) << "the first specimen came prepared by its read job";
  EXPECT_NEAR(radiusInTheMiddle(0), 1.0, 0.01);

  window.selectRow(1);  // small: prepared on the window's thread, at once
  EXPECT_FALSE(specimenView.preparing());
  EXPECT_EQ(shownTriangles(), 1280u);

  window.selectRow(2);  // large, never prepared
  EXPECT_TRUE(specimenView.preparing());
  EXPECT_EQ(window.scene().view().surfaceCount(), 0) << "the small specimen went at once";
  ASSERT_TRUE(waitFor([&] { return shownTriangles() > 0; }));
  EXPECT_FALSE(specimenView.preparing());
  EXPECT_EQ(shownTriangles(), 20480u);
  EXPECT_NEAR(radiusInTheMiddle(2), 2.0, 0.02) << "it came fitted into the view";

  window.selectRow(0);  // the first one, kept since it was shown: no preparation
  EXPECT_FALSE(specimenView.preparing());
  EXPECT_NEAR(radiusInTheMiddle(0), 1.0, 0.01);
  window.selectRow(2);  // and back: kept too
  EXPECT_FALSE(specimenView.preparing());
  EXPECT_NEAR(radiusInTheMiddle(2), 2.0, 0.02);

  // Moved on while one is prepared (only the last large surface shown, radius 2, is kept): it
  // never replaces the specimen selected since.
  window.selectRow(1);
  window.selectRow(0);
  ASSERT_TRUE(specimenView.preparing());
  window.selectRow(1);
  EXPECT_FALSE(specimenView.preparing());
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 1000) QApplication::processEvents(QEventLoop::AllEvents, 20);
  EXPECT_EQ(shownTriangles(), 1280u) << "the late preparation was dropped";
  EXPECT_EQ(window.scene().view().surfaceCount(), 1);
  fs::remove_all(folder);
}
}  // namespace
