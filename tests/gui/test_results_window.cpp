// The analysis and results half of the desktop application, driven in process with QTest on the
// real widgets: run the pipeline on the bundled sample from the Analysis panel and wait for the
// end, move the morph slider and compare the shown surface with (1 − t)·from + t·to read from the
// results folder, export figures, cancel a run. Screenshots of each state go to
// <build>/test-artifacts/gui-results/ (look at them). Needs an X display (xvfb-run).
#include "tests/common/sanitizers.h"
#include "tests/gui/results_gui_fixture.h"

namespace {

using namespace ms::test::results_gui;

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

// The main view's colour at the pixel of each of `vertices` that the view sees unobstructed (a
// pick at that pixel hits the surface within `tolerance` of the vertex), away from the scalar bar
// (right fifth) and the orientation axes (bottom-left corner).
std::vector<QColor> seenColours(ResultsWindow& results, const std::vector<int>& vertices, double tolerance) {
  SceneWidget& widget = results.mainView();
  widget.refresh();
  QApplication::processEvents();
  const QImage image = widget.screen()->grabWindow(widget.winId()).toImage();
  const std::vector<Vec3>& shown = results.shownPositions();
  std::vector<QColor> out;
  for (int v : vertices) {
    const auto at = widget.view().worldToDisplay(shown[static_cast<std::size_t>(v)]);
    if (!at) continue;
    const auto hit = widget.view().pick(at->x(), at->y());
    if (!hit || (hit->position - shown[static_cast<std::size_t>(v)]).norm() > tolerance) continue;
    const int x = static_cast<int>(std::lround(at->x())), y = static_cast<int>(std::lround(at->y()));
    if (x < 0 || y < 0 || x >= image.width() * 4 / 5 || y >= image.height()) continue;
    if (x < image.width() / 5 && y > image.height() * 3 / 4) continue;
    out.push_back(image.pixelColor(x, y));
  }
  return out;
}

template <typename Predicate>
double fractionOf(const std::vector<QColor>& colours, Predicate predicate) {
  if (colours.empty()) return 0.0;
  return static_cast<double>(std::count_if(colours.begin(), colours.end(), predicate)) / static_cast<double>(colours.size());
}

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
  const gui::ResultsFolder& f = results.model()->folder();
  ASSERT_TRUE(f.compareFrom.has_value());
  const TriangleMesh from = readMesh(f.meanMesh(*f.compareFrom));
  const TriangleMesh to = readMesh(f.meanMesh(*f.compareTo));
  // The window shows the shapes in the figures' canonical pose (viz/views/view_pose.h), as render does.
  const viz::Pose pose = viz::figurePose(f.core);
  auto* slider = results.findChild<QSlider*>(QStringLiteral("morphSlider"));
  ASSERT_NE(slider, nullptr);
  for (int value : {0, 300, 1000}) {
    slider->setValue(value);
    const double t = value / 1000.0;
    const std::vector<Vec3>& shown = results.shownPositions();
    ASSERT_EQ(shown.size(), from.vertices.size());
    double worst = 0.0, moved = 0.0;
    for (std::size_t i = 0; i < shown.size(); ++i) {
      worst = std::max(worst, (shown[i] - pose.apply((1.0 - t) * from.vertices[i] + t * to.vertices[i])).norm());
      moved = std::max(moved, (shown[i] - pose.apply(from.vertices[i])).norm());
    }
    EXPECT_LT(worst, 1e-9) << "t = " << t;
    if (value > 0) {
      EXPECT_GT(moved, 1e-4) << "t = " << t << ": the surface did not move";
    }
    if (value == 300) saveGrab(results, "morph_t030.png");
  }
  // The window fits an ordinary 1366 × 768 screen.
  EXPECT_LE(results.minimumSizeHint().width(), 1366);
  EXPECT_LE(results.minimumSizeHint().height(), 768 - 60);

  // The normal map (the paper's green-red, as render): red where the surface moved out (normal
  // displacement > 0), green where it moved in; without the field, neither.
  auto* gridBox = results.findChild<QCheckBox*>(QStringLiteral("resultsGrid"));
  gridBox->setChecked(false);  // its lines would cover pixels
  auto* fieldCombo = results.findChild<QComboBox*>(QStringLiteral("resultsField"));
  ASSERT_NE(fieldCombo, nullptr);
  const std::vector<double> normal = readResultsField(f.comparisonMesh(), "normal_displacement");
  ASSERT_EQ(normal.size(), from.vertices.size());
  std::vector<int> order(normal.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return normal[a] > normal[b]; });
  // The tenth most outward and inward vertices, away from the (red) landmark markers.
  std::vector<LabelledPoint> landmarks = meanLandmarks(f.core, *f.compareTo);
  for (const LabelledPoint& l : meanLandmarks(f.core, *f.compareFrom)) landmarks.push_back(l);
  const double diagonal = boundingBox(from).diagonal();
  auto awayFromLandmarks = [&](int v) {
    for (const LabelledPoint& l : landmarks)
      if ((pose.apply(l.position) - results.shownPositions()[static_cast<std::size_t>(v)]).norm() < 0.08 * diagonal) return false;
    return true;
  };
  std::vector<int> outward, inward;
  for (std::size_t k = 0; k < order.size() / 10; ++k) {
    if (normal[order[k]] > 0.0 && awayFromLandmarks(order[k])) outward.push_back(order[k]);
    const int in = order[order.size() - 1 - k];
    if (normal[in] < 0.0 && awayFromLandmarks(in)) inward.push_back(in);
  }
  const double tolerance = 0.01 * diagonal;
  auto reddish = [](const QColor& c) { return c.red() > c.green() + 25 && c.red() > c.blue() + 25; };
  auto greenish = [](const QColor& c) { return c.green() > c.red() + 25; };
  fieldCombo->setCurrentIndex(fieldCombo->findData(static_cast<int>(ResultsField::None)));
  const std::vector<QColor> plain = seenColours(results, outward, tolerance);
  saveGrab(results, "map_none.png");
  fieldCombo->setCurrentIndex(fieldCombo->findData(static_cast<int>(ResultsField::NormalDisplacement)));
  const std::vector<QColor> movedOut = seenColours(results, outward, tolerance);
  const std::vector<QColor> movedIn = seenColours(results, inward, tolerance);
  std::printf("[ colours ] seen outward %zu, inward %zu vertices\n", movedOut.size(), movedIn.size());
  ASSERT_GE(movedOut.size(), 4u);
  ASSERT_GE(movedIn.size(), 4u);
  EXPECT_GE(fractionOf(movedOut, reddish), 0.75) << "the surface that moved out is not red";
  EXPECT_GE(fractionOf(movedIn, greenish), 0.75) << "the surface that moved in is not green";
  EXPECT_LE(fractionOf(plain, reddish), 0.25) << "without the normal map the surface is red already";
  saveGrab(results, "map_normal_displacement.png");

  // The grid and LOD overlays follow the morph (viz/views objects, updated in place).
  gridBox->setChecked(true);
  results.findChild<QCheckBox*>(QStringLiteral("resultsLod"))->setChecked(true);
  slider->setValue(600);
  saveGrab(results, "morph_grid_lod.png");
  results.findChild<QCheckBox*>(QStringLiteral("resultsLod"))->setChecked(false);

  // Tangential arrows on the moving surface; textures on the sphere map (the morph keeps its positions).
  results.findChild<QCheckBox*>(QStringLiteral("resultsArrows"))->setChecked(true);
  saveGrab(results, "morph_arrows.png");
  results.findChild<QCheckBox*>(QStringLiteral("resultsArrows"))->setChecked(false);
  auto* texture = results.findChild<QComboBox*>(QStringLiteral("resultsTexture"));
  ASSERT_NE(texture, nullptr);
  for (auto [kind, name] : {std::pair(SurfaceTexture::Checkerboard, "morph_checkerboard.png"),
                            std::pair(SurfaceTexture::CameraFixedGrid, "morph_camera_fixed_grid.png")}) {
    texture->setCurrentIndex(texture->findData(static_cast<int>(kind)));
    EXPECT_EQ(results.mainView().view().surfaceCount(), 2) << "the textured copy stands in for the surface";
    saveGrab(results, name);
  }
  texture->setCurrentIndex(texture->findData(static_cast<int>(SurfaceTexture::None)));
  EXPECT_EQ(results.shownPositions().size(), from.vertices.size());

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
  QString texts, svgWidth, svgHeight;
  while (!xml.atEnd()) {
    if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QStringLiteral("svg") && svgWidth.isEmpty()) {
      svgWidth = xml.attributes().value(QStringLiteral("width")).toString();
      svgHeight = xml.attributes().value(QStringLiteral("height")).toString();
    }
    if (xml.tokenType() == QXmlStreamReader::StartElement && xml.name() == QStringLiteral("text"))
      texts += xml.readElementText(QXmlStreamReader::IncludeChildElements) + QLatin1Char('|');
  }
  EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
  EXPECT_TRUE(texts.contains(QStringLiteral("Normal displacement"))) << texts.toStdString();
  // GL2PS gives the page in points, one per pixel of the figure.
  EXPECT_EQ(svgWidth, QStringLiteral("640pt"));
  EXPECT_EQ(svgHeight, QStringLiteral("480pt"));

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
  // The TPS view shows (1 − t)·from + t·TPS(from) at the main view's t.
  ASSERT_NE(results.tpsScene(), nullptr);
  const TriangleMesh tpsWarp = readMesh(f.tpsMesh());
  const std::vector<Vec3>& tpsShown = results.tpsScene()->positions();
  ASSERT_EQ(tpsShown.size(), tpsWarp.vertices.size());
  double tpsOff = 0.0;
  for (std::size_t i = 0; i < tpsShown.size(); ++i)
    tpsOff = std::max(tpsOff, (tpsShown[i] - pose.apply(0.4 * from.vertices[i] + 0.6 * tpsWarp.vertices[i])).norm());
  EXPECT_LT(tpsOff, 1e-9);
  // A camera move in the TPS view is followed by the main one too.
  QTest::mousePress(&results.tpsView(), Qt::LeftButton, {}, QPoint(120, 100));
  QTest::mouseMove(&results.tpsView(), QPoint(60, 160));
  QTest::mouseRelease(&results.tpsView(), Qt::LeftButton, {}, QPoint(60, 160));
  QTest::qWait(50);
  EXPECT_LT((results.mainView().view().camera().position - results.tpsView().view().camera().position).norm(), 1e-12);
  EXPECT_GT((results.mainView().view().camera().position - mainCamera.position).norm(), 1e-6) << "the drag did not turn the camera";
  tps->setChecked(false);

  // A PC's shape at k SD from the slider: mean + k·sd·v, from the run's ±K SD shapes (linear in k).
  auto* shape = results.findChild<QComboBox*>(QStringLiteral("resultsShape"));
  shape->setCurrentIndex(shape->findData(static_cast<int>(ResultsShape::PcShape)));
  auto* sd = results.findChild<QSlider*>(QStringLiteral("pcShapeSlider"));
  ASSERT_NE(sd, nullptr);
  sd->setValue(-15);  // −1.5 SD
  const TriangleMesh pcMinus = readMesh(f.pcShape(0, false)), pcPlus = readMesh(f.pcShape(0, true));
  const std::vector<Vec3> pc = morphPositions(pcMinus.vertices, pcPlus.vertices, (-1.5 / f.pcShapeStandardDeviations + 1.0) / 2.0);
  ASSERT_EQ(results.shownPositions().size(), pc.size());
  double pcOff = 0.0;
  for (std::size_t i = 0; i < pc.size(); ++i) pcOff = std::max(pcOff, (results.shownPositions()[i] - pose.apply(pc[i])).norm());
  EXPECT_LT(pcOff, 1e-9);
  saveGrab(results, "pc1_minus_1_5_sd.png");

  // The PCA panel: a click on a specimen's point shows that specimen's remesh.
  // The PCA panel (viz::ChartView, the chart of render --view pca): hovering a point names its
  // specimen, a click on it shows that specimen's remesh.
  PcaScatterPanel& pca = results.pcaPanel();
  ASSERT_TRUE(pca.hasScores());
  ASSERT_EQ(f.pca.ids.size(), 6u);
  const std::string id = f.pca.ids[4];
  const auto at = pca.plot().pixelOf(id);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(pca.plot().specimenAt(*at), std::optional<std::string>(id));
  QTest::mouseMove(&pca.plot(), at->toPoint());
  QTest::qWait(50);
  EXPECT_TRUE(QToolTip::text().contains(QString::fromStdString(id))) << QToolTip::text().toStdString();
  QTest::mouseClick(&pca.plot(), Qt::LeftButton, {}, at->toPoint());
  // Its remesh in the aligned space of the means: its row of semilandmarks.csv, read here.
  std::ifstream semilandmarks(out / "semilandmarks.csv");
  std::string row;
  std::vector<Vec3> aligned;
  while (std::getline(semilandmarks, row)) {
    if (row.rfind(id + ",", 0) != 0) continue;
    std::istringstream values(row.substr(id.size() + 1));
    std::string x, y, z;
    while (std::getline(values, x, ',') && std::getline(values, y, ',') && std::getline(values, z, ','))
      aligned.emplace_back(std::stod(x), std::stod(y), std::stod(z));
  }
  ASSERT_EQ(results.shownPositions().size(), aligned.size());
  double off = 0.0;
  for (std::size_t i = 0; i < aligned.size(); ++i) off = std::max(off, (results.shownPositions()[i] - pose.apply(aligned[i])).norm());
  EXPECT_LT(off, 1e-12) << "the clicked point's specimen " << id << " is not the one shown";
  saveGrab(results, "pca_specimen.png");
  shape->setCurrentIndex(shape->findData(static_cast<int>(ResultsShape::SpecimenSphere)));
  saveGrab(results, "specimen_sphere.png");
  shape->setCurrentIndex(shape->findData(static_cast<int>(ResultsShape::Specimen)));

  // The morph animation through render's code: three frames of the asked size, t = 0, 0.5, 1
  // (different pictures: the surface moved), and the Ogg video beside them.
  const fs::path animation = out.parent_path() / "animation";
  const auto written = results.exportMorphAnimation(QString::fromStdString(animation.string()), 3, 160, 120);
  EXPECT_GE(written.size(), 4u);
  const QImage first(QString::fromStdString((animation / "frame_0000.png").string()));
  const QImage last(QString::fromStdString((animation / "frame_0002.png").string()));
  EXPECT_EQ(first.size(), QSize(160, 120));
  EXPECT_EQ(last.size(), QSize(160, 120));
  EXPECT_NE(first, last) << "the morph did not move between t = 0 and t = 1";
  EXPECT_GT(fs::file_size(animation / "morph.ogv"), 0u);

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
  // Within a second, as the user is promised; AddressSanitizer slows every step of the run and of
  // the event loop several times, so its build allows five.
  EXPECT_LT(seconds, ms::test::underAddressSanitizer() ? 5.0 : 1.0);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".results.incomplete"), std::string::npos) << entry.path();
}

// Not a timing assertion: the frame rate of the morph slider on a level-7 surface (163,842
// vertices), as a user drags it (viz::MorphView::setT: surface, grid and landmarks rewritten in
// place, then the render), and of Play.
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
  const viz::SceneView& view = results.mainView().view();
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 327680u) << "a step of the slider draws the whole surface";
  // The slider held down and dragged (sliderPressed, as the mouse does): each frame draws the
  // surface as its level 6 (81,920 triangles), the release draws it whole.
  slider->setSliderDown(true);
  std::vector<double> dragFrames, dragRenders;
  for (int i = 1; i <= 7; ++i) {
    QElapsedTimer clock;
    clock.start();
    slider->setValue(500 + 60 * i);
    dragFrames.push_back(clock.nsecsElapsed() * 1e-6);
    dragRenders.push_back(results.lastRenderMs());
    EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 81920u) << "drag frame " << i;
  }
  saveGrab(results, "morph_level7_dragging.png");
  slider->setSliderDown(false);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 327680u) << "the release draws the whole surface";
  std::printf("[ timing ] morph slider dragged on the level-7 surface (drawn as its level 6), median of %zu: %.1f ms "
              "(%.1f fps), render %.1f ms\n",
              dragFrames.size(), median(dragFrames), 1000.0 / median(dragFrames), median(dragRenders));
  // Play: t follows the clock; the frames shown in the last whole second.
  results.setPlaying(true);
  QTest::qWait(2500);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 81920u) << "playing draws the level 6";
  results.setPlaying(false);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 327680u) << "the pause draws the whole surface";
  std::printf("[ timing ] morph playback on the level-7 surface: %.1f fps (last second measured)\n", results.playbackFps());
  EXPECT_GT(results.playbackFps(), 0.0);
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
