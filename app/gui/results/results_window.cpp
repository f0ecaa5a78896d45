#include "app/gui/results/results_window.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QEvent>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/gui/results/pca_scatter_widget.h"
#include "app/gui/scene_widget.h"
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "viz/render/figure_output.h"
#include "viz/views/figure.h"

namespace ms::gui {
namespace {

constexpr double kSweepSeconds = 2.0;  // one pass of the morph from t = 0 to 1 while playing

const viz::Rgb kBackgroundBottom{0.13, 0.15, 0.19};
const viz::Rgb kBackgroundTop{0.36, 0.39, 0.46};

void prepareView(viz::SceneView& view) {
  view.setBackground(kBackgroundBottom, kBackgroundTop);
  view.setOrientationAxesVisible(true);
}

viz::FigureOutput::Format figureFormat(const QString& format) {
  if (format == QStringLiteral("svg")) return viz::FigureOutput::Format::Svg;
  if (format == QStringLiteral("pdf")) return viz::FigureOutput::Format::Pdf;
  if (format == QStringLiteral("png")) return viz::FigureOutput::Format::Png;
  throw InvalidInputError("Unknown figure format '" + format.toStdString() + "' (png, svg or pdf).");
}

// The colour range of `values`: [min, max], or [-m, m] with m = max |value| for signed fields.
std::pair<double, double> automaticRange(const std::vector<double>& values, bool symmetric) {
  if (values.empty()) return {0.0, 1.0};
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  if (symmetric) {
    const double m = std::max(std::abs(*low), std::abs(*high));
    return m > 0.0 ? std::pair(-m, m) : std::pair(-1.0, 1.0);
  }
  return *low < *high ? std::pair(*low, *high) : std::pair(*low, *low + 1.0);
}

}  // namespace

ResultsWindow::ResultsWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("resultsWindow"));
  setWindowTitle(tr("Results — MorphoSphere"));
  mainView_ = new SceneWidget;
  tpsView_ = new SceneWidget;
  prepareView(mainView_->view());
  prepareView(tpsView_->view());
  // The TPS morph below the consistent one, as in the paper's morph figure (render's morph_row.png):
  // a skull seen from the side is wide and flat, so two views one above the other both stay wide.
  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(mainView_);
  splitter->addWidget(tpsView_);
  tpsView_->hide();
  setCentralWidget(splitter);
  buildControls();
  mainView_->installEventFilter(this);
  tpsView_->installEventFilter(this);
  playTimer_.setInterval(0);  // as fast as frames can be shown; t follows the clock
  connect(&playTimer_, &QTimer::timeout, this, &ResultsWindow::advancePlayback);
}

ResultsWindow::~ResultsWindow() = default;

void ResultsWindow::showSpecimen(const QString& id) {
  if (!model_) return;
  const QSignalBlocker block(specimenCombo_);
  specimenCombo_->setCurrentText(id);
  const int specimen = shapeCombo_->findData(static_cast<int>(ResultsShape::Specimen));
  if (shapeCombo_->currentIndex() != specimen && shapeCombo_->currentIndex() !=
                                                     shapeCombo_->findData(static_cast<int>(ResultsShape::SpecimenSphere))) {
    const QSignalBlocker blockShape(shapeCombo_);
    shapeCombo_->setCurrentIndex(specimen);
  }
  optionsChanged();
}

void ResultsWindow::openFolder(const QString& folder) {
  auto model = std::make_unique<ResultsViewModel>(openResultsFolder(folder.toStdString()));
  // Both scenes read the folder's pose before anything is replaced: a bad folder leaves the old one shown.
  auto mainScene = std::make_unique<ResultsScene>(mainView_->view(), model->folder().core);
  auto tpsScene = std::make_unique<ResultsScene>(tpsView_->view(), model->folder().core);
  setPlaying(false);
  if (mainScene_) mainScene_->clear();
  if (tpsScene_) tpsScene_->clear();
  model_ = std::move(model);
  mainScene_ = std::move(mainScene);
  tpsScene_ = std::move(tpsScene);
  fieldShown_.reset();
  syncControlsFromModel();
  pcaPanel_->setResults(model_->folder());
  setWindowTitle(tr("%1 — Results — MorphoSphere").arg(QDir(folder).dirName()));
  showSceneOf(model_->options(), /*fitCamera=*/true);
  showShape(/*rebuild=*/false);
  fitCamerasLater();
}

// After the layout has given the views their sizes (a posted event, handled before this call).
void ResultsWindow::fitCamerasLater() {
  QMetaObject::invokeMethod(this, [this] { fitCameras(); }, Qt::QueuedConnection);
}

void ResultsWindow::fitCameras() {
  if (!mainScene_) return;
  cameraTouched_ = false;
  // The scalar bar's box, as the view sizes it (device pixels), and room for the landmark labels
  // that stand to the right of their points (a name like "occipital_pole").
  const int bar = static_cast<int>(std::ceil(mainView_->view().scalarBarReservedPixels() / mainView_->devicePixelRatioF()));
  const int labels = 70;
  mainScene_->fitCamera(mainView_->width(), mainView_->height(), bar + labels);
  mainView_->refresh();
  if (tpsView_->isVisible()) linkCamera(*mainView_, *tpsView_);
}

void ResultsWindow::syncControlsFromModel() {
  syncing_ = true;
  const ResultsFolder& f = model_->folder();
  const ResultsViewOptions& o = model_->options();
  specimenCombo_->clear();
  for (const std::string& id : f.specimenIds) specimenCombo_->addItem(QString::fromStdString(id));
  specimenCombo_->setCurrentText(QString::fromStdString(o.specimen));
  componentSpin_->setRange(1, std::max(1, f.pca.componentCount()));
  componentSpin_->setValue(o.component + 1);
  sdSlider_->setValue(static_cast<int>(std::lround(o.standardDeviations * 10.0)));
  morphSlider_->setValue(static_cast<int>(o.t * kSliderSteps + 0.5));
  shapeCombo_->setCurrentIndex(shapeCombo_->findData(static_cast<int>(o.shape)));
  fieldCombo_->setCurrentIndex(fieldCombo_->findData(static_cast<int>(o.field)));
  // Without a comparison there is no group morph, TPS or comparison field.
  const bool comparison = model_->hasComparison();
  tpsBox_->setEnabled(comparison);
  fieldCombo_->setEnabled(comparison);
  syncing_ = false;
}

void ResultsWindow::optionsChanged() {
  if (syncing_ || !model_) return;
  ResultsViewOptions o = model_->options();
  o.shape = static_cast<ResultsShape>(shapeCombo_->currentData().toInt());
  o.specimen = specimenCombo_->currentText().toStdString();
  o.component = componentSpin_->value() - 1;
  o.standardDeviations = sdSlider_->value() / 10.0;
  o.t = static_cast<double>(morphSlider_->value()) / kSliderSteps;
  o.field = static_cast<ResultsField>(fieldCombo_->currentData().toInt());
  const int map = mapCombo_->currentData().toInt();
  o.colorMap = map < 0 ? std::nullopt : std::optional<viz::ColorMap>(static_cast<viz::ColorMap>(map));
  o.rangeLow = autoRangeBox_->isChecked() ? std::nullopt : std::optional<double>(lowSpin_->value());
  o.rangeHigh = autoRangeBox_->isChecked() ? std::nullopt : std::optional<double>(highSpin_->value());
  const ResultsViewOptions before = model_->options();
  // A new shape (or component, or specimen) is a new scene; t and the SD multiple move it in place.
  const bool specimenShape = o.shape == ResultsShape::Specimen || o.shape == ResultsShape::SpecimenSphere;
  const bool rebuild = !model_->sameMeshAs(o) || o.shape != before.shape ||
                       (specimenShape && o.specimen != before.specimen) ||
                       (o.shape == ResultsShape::PcShape && o.component != before.component);
  try {
    model_->setOptions(o);
  } catch (const ms::Error& e) {
    caption_->setText(QString::fromStdString(e.what()));
    syncControlsFromModel();
    return;
  }
  showShape(rebuild);
}

SceneLayers ResultsWindow::layers() const {
  SceneLayers l;
  l.grid = gridBox_->isChecked();
  l.gridSpacingDegrees = gridSpacingSpin_->value();
  l.gridFamilies = static_cast<viz::GridFamilies>(gridFamilyCombo_->currentData().toInt());
  l.lod = lodBox_->isChecked();
  l.texture = static_cast<SurfaceTexture>(textureCombo_->currentData().toInt());
  l.arrows = arrowsBox_->isChecked();
  l.arrowSampleLevel = arrowDensitySpin_->value();
  l.arrowLongestRelative = arrowScaleSpin_->value() / 100.0;
  l.edges = edgesBox_->isChecked();
  return l;
}

// The TPS morph has no correspondence of its own to draw arrows of: the rest as in the main view.
SceneLayers ResultsWindow::tpsLayers() const {
  SceneLayers l = layers();
  l.arrows = false;
  return l;
}

void ResultsWindow::layersChanged() {
  if (!model_) return;
  try {
    mainScene_->setLayers(layers());
    if (tpsScene_->showsMorph()) tpsScene_->setLayers(tpsLayers());
    prepareView(mainView_->view());
    prepareView(tpsView_->view());
  } catch (const ms::Error& e) {
    caption_->setText(QString::fromStdString(e.what()));
  }
  fieldShown_.reset();  // a rebuilt morph has lost its colours
  showShape(/*rebuild=*/false);
}

// The scene of the options' shape, new: the morph through viz::MorphView, the others as surfaces of
// the folder in the same pose (the camera kept, so that shapes compare from one viewpoint).
void ResultsWindow::showSceneOf(const ResultsViewOptions& o, bool fitCamera) {
  const ResultsFolder& f = model_->folder();
  fieldShown_.reset();
  if (o.shape == ResultsShape::GroupMorph) {
    mainScene_->showMorph(/*tps=*/false, o.t, layers(), fitCamera);
    prepareView(mainView_->view());  // the figure's white ground is for print; the window keeps its own
    return;
  }
  tpsScene_->clear();
  TriangleMesh shape = model_->mesh();
  shape.vertices = model_->positions();
  std::vector<LabelledPoint> landmarks;
  if (o.shape == ResultsShape::Specimen) landmarks = alignedLandmarks(f.core, o.specimen);
  if (o.shape == ResultsShape::SpecimenSphere) landmarks = consensusLandmarks(f.core);
  const SceneSurfaceKind kind = o.shape == ResultsShape::SpecimenSphere ? SceneSurfaceKind::Sphere : SceneSurfaceKind::Remesh;
  // The sphere has another size than the shapes: brought into view (and out again).
  const bool resize = fitCamera || (kind == SceneSurfaceKind::Sphere) != sphereShown_;
  mainScene_->showSurface(shape, kind, landmarks, layers(), resize);
  sphereShown_ = kind == SceneSurfaceKind::Sphere;
  if (resize) fitCamerasLater();
}

void ResultsWindow::colourSurface(const ResultsViewOptions& o, bool rebuilt) {
  const auto surface = mainScene_->surface();
  if (!surface) return;
  viz::SceneView& view = mainView_->view();
  const auto field = model_->field();
  if (field && (rebuilt || !fieldShown_ || *fieldShown_ != o.field || o.colorMap != mapShown_)) {
    viz::ScalarColoring coloring;
    coloring.name = field->title;
    coloring.units = field->units;
    coloring.values = field->values;
    coloring.map = o.colorMap.value_or(field->automaticMap);
    coloring.symmetricAroundZero = field->signedField;
    view.setScalars(*surface, coloring);
    fieldRange_ = automaticRange(field->values, field->signedField);
  } else if (!field && fieldShown_) {
    view.clearScalars(*surface);
  }
  fieldShown_ = field ? std::optional<ResultsField>(o.field) : std::nullopt;
  mapShown_ = o.colorMap;
  if (!field) return;
  const double low = o.rangeLow.value_or(fieldRange_.first);
  const double high = o.rangeHigh.value_or(fieldRange_.second);
  if (low < high) view.setScalarRange(*surface, low, high);
  if (!o.rangeLow) {
    // Automatic: show the range in use, as the start of a typed one.
    const bool wasSyncing = syncing_;
    syncing_ = true;
    lowSpin_->setValue(fieldRange_.first);
    highSpin_->setValue(fieldRange_.second);
    syncing_ = wasSyncing;
  }
}

void ResultsWindow::showShape(bool rebuild) {
  if (!model_) return;
  const ResultsViewOptions& o = model_->options();
  const bool morph = o.shape == ResultsShape::GroupMorph;
  specimenCombo_->setEnabled(o.shape == ResultsShape::Specimen || o.shape == ResultsShape::SpecimenSphere);
  componentSpin_->setEnabled(o.shape == ResultsShape::PcShape);
  sdSlider_->setEnabled(o.shape == ResultsShape::PcShape);
  sdLabel_->setText(QStringLiteral("%1 SD").arg(o.standardDeviations, 0, 'f', 1).replace(QStringLiteral("-"), QStringLiteral("−")));
  if (o.standardDeviations > 0.0) sdLabel_->setText(QLatin1Char('+') + sdLabel_->text());
  morphSlider_->setEnabled(morph);
  playButton_->setEnabled(morph);
  arrowsBox_->setEnabled(morph);
  fieldCombo_->setEnabled(morph && model_->hasComparison());  // the comparison's fields live on the morph
  lodBox_->setEnabled(o.shape != ResultsShape::SpecimenSphere);
  morphLabel_->setText(QStringLiteral("t = %1").arg(o.t, 0, 'f', 3));
  std::optional<std::string> selected;
  if (o.shape == ResultsShape::Specimen || o.shape == ResultsShape::SpecimenSphere) selected = o.specimen;
  pcaPanel_->plot().setSelected(selected);
  try {
    QElapsedTimer update;
    update.start();
    if (rebuild) {
      showSceneOf(o, /*fitCamera=*/false);
    } else if (morph) {
      mainScene_->setT(o.t);
    } else if (o.shape == ResultsShape::PcShape) {
      mainScene_->setPositions(model_->positions());
    }
    const bool tps = morph && tpsBox_->isChecked() && model_->hasComparison();
    // The views change their width: both framed again (the shape whole in the narrower view).
    if (tps != tpsView_->isVisible()) fitCamerasLater();
    tpsView_->setVisible(tps);
    if (tps) {
      if (!tpsScene_->showsMorph()) {
        tpsScene_->showMorph(/*tps=*/true, o.t, tpsLayers(), /*fitCamera=*/false);
        prepareView(tpsView_->view());
        tpsView_->view().setCamera(mainView_->view().camera());
      } else {
        tpsScene_->setT(o.t);
      }
    }
    lastUpdateMs_ = static_cast<double>(update.nsecsElapsed()) * 1e-6;
    colourSurface(o, rebuild);
    QString caption = QString::fromStdString(model_->caption());
    if (const auto field = model_->field()) {
      caption += tr("\nColour: %1%2, lengths of the unit-volume Procrustes shapes.")
                     .arg(QString::fromStdString(field->title))
                     .arg(o.field == ResultsField::NormalDisplacement ? tr(" (+ outward)")
                          : o.field == ResultsField::LogAreaRatio    ? tr(" (+ expands)")
                                                                     : QString());
    }
    if (tps) caption += tr("\nBelow: the landmark-only TPS morph at the same t.");
    caption_->setText(caption);
  } catch (const ms::Error& e) {
    caption_->setText(QString::fromStdString(e.what()));
  }
  QElapsedTimer render;
  render.start();
  mainView_->refresh();
  lastRenderMs_ = static_cast<double>(render.nsecsElapsed()) * 1e-6;
  if (tpsView_->isVisible()) tpsView_->refresh();
  emit shown();
}

bool ResultsWindow::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (type == QEvent::MouseButtonPress || type == QEvent::Wheel) cameraTouched_ = true;
  // Until the user turns or zooms, the shape stays framed as the views change size (the TPS view
  // opening beside, the window resized).
  if (type == QEvent::Resize && watched == mainView_ && !cameraTouched_) fitCamerasLater();
  if (type == QEvent::MouseMove || type == QEvent::Wheel || type == QEvent::MouseButtonRelease) {
    SceneWidget* from = watched == tpsView_ ? tpsView_ : mainView_;
    SceneWidget* to = from == mainView_ ? tpsView_ : mainView_;
    // After the widget has handled the event (and so moved its camera).
    QMetaObject::invokeMethod(this, [this, from, to] { linkCamera(*from, *to); }, Qt::QueuedConnection);
  }
  return QMainWindow::eventFilter(watched, event);
}

void ResultsWindow::linkCamera(SceneWidget& from, SceneWidget& to) {
  ResultsScene* fromScene = &from == mainView_ ? mainScene_.get() : tpsScene_.get();
  ResultsScene* toScene = &to == mainView_ ? mainScene_.get() : tpsScene_.get();
  if (fromScene) {
    fromScene->cameraMoved();  // the camera-fixed grid turns with the camera
    from.refresh();
  }
  if (!to.isVisible()) return;
  to.view().setCamera(from.view().camera());
  if (toScene) toScene->cameraMoved();
  to.refresh();
}

const std::vector<Vec3>& ResultsWindow::shownPositions() const {
  static const std::vector<Vec3> none;
  return mainScene_ ? mainScene_->positions() : none;
}

void ResultsWindow::setMorphT(double t) { morphSlider_->setValue(static_cast<int>(std::clamp(t, 0.0, 1.0) * kSliderSteps + 0.5)); }

void ResultsWindow::setPlaying(bool playing) {
  if (playing == playTimer_.isActive()) return;
  playButton_->setChecked(playing);
  playButton_->setText(playing ? tr("Pause") : tr("Play"));
  if (playing) {
    playT_ = static_cast<double>(morphSlider_->value()) / kSliderSteps;
    playClock_.start();
    fpsClock_.start();
    framesThisSecond_ = 0;
    playTimer_.start();
  } else {
    playTimer_.stop();
  }
  updateAnimating();
}

void ResultsWindow::updateAnimating() {
  const bool animating = playTimer_.isActive() || morphSlider_->isSliderDown() || sdSlider_->isSliderDown();
  if (animating == animating_) return;
  animating_ = animating;
  for (SceneWidget* view : {mainView_, tpsView_}) {
    view->view().setAnimating(animating);
    if (!animating && view->isVisible()) view->refresh();  // the last shape, whole
  }
}

void ResultsWindow::advancePlayback() {
  // t follows the clock (ping-pong), so slow frames skip ahead instead of slowing the morph down;
  // kept in full precision, since a fast frame moves it by less than one slider step. A frame is
  // shown (and counted) when the slider's step changes.
  const double dt = static_cast<double>(playClock_.nsecsElapsed()) * 1e-9 / kSweepSeconds;
  playClock_.restart();
  const int shownStep = morphSlider_->value();
  if (shownStep != static_cast<int>(playT_ * kSliderSteps + 0.5)) playT_ = static_cast<double>(shownStep) / kSliderSteps;  // moved by hand
  playT_ += playDirection_ * dt;
  if (playT_ >= 1.0 || playT_ <= 0.0) {
    playT_ = std::clamp(playT_, 0.0, 1.0);
    playDirection_ = -playDirection_;
  }
  setMorphT(playT_);
  if (morphSlider_->value() != shownStep) ++framesThisSecond_;
  if (fpsClock_.elapsed() >= 1000) {
    playbackFps_ = framesThisSecond_ * 1000.0 / static_cast<double>(fpsClock_.restart());
    framesThisSecond_ = 0;
  }
}

bool ResultsWindow::hasPca() const { return model_ && model_->folder().pca.componentCount() > 0; }

void ResultsWindow::exportFigure(const FigureRequest& request) {
  viz::FigureOutput out;
  out.path = request.path.toStdString();
  out.width = request.width;
  out.height = request.height;
  out.format = figureFormat(request.format);
  out.transparentBackground = request.transparentBackground;
  if (request.view == FigureRequest::View::Pca) {
    if (!hasPca()) throw InvalidInputError("These results have no PCA to plot.");
    // render --view pca's own figure, of the components the panel shows.
    viz::FigureSpec spec;
    spec.view = viz::ViewKind::Pca;
    spec.principalComponents = pcaPanel_->components();
    viz::renderFigure(model_->folder().core, spec, out);
    return;
  }
  SceneWidget& widget = request.view == FigureRequest::View::Tps ? *tpsView_ : *mainView_;
  widget.view().exportFigure(out);
}

std::vector<std::filesystem::path> ResultsWindow::exportMorphAnimation(const QString& folder, int frames, int width,
                                                                      int height, const ms::Progress& progress) {
  if (!model_ || !model_->hasComparison()) throw InvalidInputError("These results have no group morph to export.");
  // render's own animation (viz::renderMorphFrames: the figures' pose and camera, all or nothing),
  // with the grid as the window shows it.
  viz::FigureSpec spec;
  spec.view = viz::ViewKind::Morph;
  spec.gridSpacingDegrees = gridSpacingSpin_->value();
  spec.gridFamilies = static_cast<viz::GridFamilies>(gridFamilyCombo_->currentData().toInt());
  return viz::renderMorphFrames(model_->folder().core, spec, folder.toStdString(), frames, width, height, progress);
}

void ResultsWindow::exportScoresCsv(const QString& path) const {
  if (!model_) throw InvalidInputError("No results are open.");
  // The run's own table, byte for byte (id, group, PC1..PCn; docs/analysis.md).
  const std::filesystem::path source = model_->folder().folder / "pca" / "scores.csv";
  std::ifstream in(source, std::ios::binary);
  if (!in) throw FileError(source, "cannot be read.");
  std::ostringstream text;
  text << in.rdbuf();
  writeTextFileAtomically(path.toStdString(), text.str());
}

void ResultsWindow::exportShownSurfacePly(const QString& path) const {
  if (!model_ || !mainScene_ || !mainScene_->surface()) throw InvalidInputError("No results surface is shown.");
  // As shown: the posed positions on the shape's own connectivity.
  const TriangleMesh& mesh = mainView_->view().surfaceMesh(*mainScene_->surface());
  writePly(path.toStdString(), mesh);
}

}  // namespace ms::gui
