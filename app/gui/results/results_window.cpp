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

namespace ms::gui {
namespace {

constexpr int kSliderSteps = 1000;
constexpr double kSweepSeconds = 2.0;  // one pass of the morph from t = 0 to 1 while playing

const viz::Rgb kBackgroundBottom{0.13, 0.15, 0.19};
const viz::Rgb kBackgroundTop{0.36, 0.39, 0.46};

void prepareView(viz::SceneView& view) {
  view.setBackground(kBackgroundBottom, kBackgroundTop);
  view.setOrientationAxesVisible(true);
}

// Shows `positions` on `connectivity`: in place when the surface exists (morph frames: no prop
// rebuilt), else as a new surface.
int showPositions(viz::SceneView& view, std::optional<int> surface, const TriangleMesh& connectivity,
                  const std::vector<Vec3>& positions, const viz::SurfaceStyle& style) {
  if (surface) {
    view.setSurfacePositions(*surface, positions);
    return *surface;
  }
  TriangleMesh mesh;
  mesh.vertices = positions;
  mesh.triangles = connectivity.triangles;
  return view.addSurface(mesh, style);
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
  auto* splitter = new QSplitter;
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

void ResultsWindow::buildControls() {
  auto* panel = new QWidget;
  shapeCombo_ = new QComboBox;
  shapeCombo_->setObjectName(QStringLiteral("resultsShape"));
  shapeCombo_->addItem(tr("Group morph"), static_cast<int>(ResultsShape::GroupMorph));
  shapeCombo_->addItem(tr("PC shape"), static_cast<int>(ResultsShape::PcShape));
  shapeCombo_->addItem(tr("Specimen (remesh)"), static_cast<int>(ResultsShape::Specimen));
  shapeCombo_->addItem(tr("Specimen on the sphere"), static_cast<int>(ResultsShape::SpecimenSphere));
  specimenCombo_ = new QComboBox;
  componentSpin_ = new QSpinBox;
  componentSpin_->setPrefix(tr("PC"));
  sdSpin_ = new QDoubleSpinBox;
  sdSpin_->setRange(-3.0, 3.0);
  sdSpin_->setSingleStep(0.1);
  sdSpin_->setSuffix(tr(" SD"));
  morphSlider_ = new QSlider(Qt::Horizontal);
  morphSlider_->setObjectName(QStringLiteral("morphSlider"));
  morphSlider_->setRange(0, kSliderSteps);
  morphLabel_ = new QLabel;
  morphLabel_->setMinimumWidth(morphLabel_->fontMetrics().horizontalAdvance(QStringLiteral("t = 0.000")));
  playButton_ = new QPushButton(tr("Play"));
  playButton_->setObjectName(QStringLiteral("morphPlay"));
  playButton_->setCheckable(true);
  auto* morphRow = new QHBoxLayout;
  morphRow->addWidget(playButton_);
  morphRow->addWidget(morphSlider_, 1);
  morphRow->addWidget(morphLabel_);
  tpsBox_ = new QCheckBox(tr("TPS morph beside (same t)"));
  tpsBox_->setObjectName(QStringLiteral("tpsBeside"));
  fieldCombo_ = new QComboBox;
  fieldCombo_->setObjectName(QStringLiteral("resultsField"));
  for (ResultsField f : {ResultsField::None, ResultsField::NormalDisplacement, ResultsField::TangentialDisplacement,
                         ResultsField::LogAreaRatio})
    fieldCombo_->addItem(tr(resultsFieldName(f)), static_cast<int>(f));
  mapCombo_ = new QComboBox;
  mapCombo_->addItem(tr("Automatic"), -1);
  mapCombo_->addItem(tr("Cool-warm (diverging)"), static_cast<int>(viz::ColorMap::CoolWarm));
  mapCombo_->addItem(tr("Viridis (sequential)"), static_cast<int>(viz::ColorMap::Viridis));
  mapCombo_->addItem(tr("Green-red (diverging, the paper's displacement)"), static_cast<int>(viz::ColorMap::GreenRed));
  mapCombo_->addItem(tr("Purple-yellow (diverging, the paper's growth)"), static_cast<int>(viz::ColorMap::PurpleYellow));
  mapCombo_->addItem(tr("Blue-orange (diverging)"), static_cast<int>(viz::ColorMap::BlueOrange));
  mapCombo_->setObjectName(QStringLiteral("resultsColorMap"));
  // The last choice of map is remembered between sessions.
  mapCombo_->setCurrentIndex(std::max(0, mapCombo_->findData(QSettings().value(QStringLiteral("results/colorMap"), -1).toInt())));
  connect(mapCombo_, &QComboBox::currentIndexChanged, this,
          [this] { QSettings().setValue(QStringLiteral("results/colorMap"), mapCombo_->currentData().toInt()); });
  autoRangeBox_ = new QCheckBox(tr("Automatic range"));
  autoRangeBox_->setChecked(true);
  lowSpin_ = new QDoubleSpinBox;
  highSpin_ = new QDoubleSpinBox;
  for (QDoubleSpinBox* s : {lowSpin_, highSpin_}) {
    s->setRange(-1e6, 1e6);
    s->setDecimals(4);
    s->setSingleStep(0.01);
    s->setEnabled(false);
  }
  auto* rangeRow = new QHBoxLayout;
  rangeRow->addWidget(autoRangeBox_);
  rangeRow->addWidget(lowSpin_);
  rangeRow->addWidget(highSpin_);
  edgesBox_ = new QCheckBox(tr("Triangle edges"));
  gridBox_ = new QCheckBox(tr("Spherical grid (15°)"));
  gridBox_->setObjectName(QStringLiteral("resultsGrid"));
  gridBox_->setToolTip(tr("The coordinate grid of the consistent parameterization, carried onto the surface."));
  lodBox_ = new QCheckBox(tr("LOD wireframe (level 3)"));
  lodBox_->setObjectName(QStringLiteral("resultsLod"));
  lodBox_->setToolTip(tr("The edges of the level-3 icosphere drawn through the remesh."));
  caption_ = new QLabel;
  caption_->setObjectName(QStringLiteral("resultsCaption"));
  caption_->setWordWrap(true);

  auto* form = new QFormLayout(panel);
  form->addRow(tr("Show:"), shapeCombo_);
  form->addRow(tr("Specimen:"), specimenCombo_);
  form->addRow(tr("Component:"), componentSpin_);
  form->addRow(tr("Shape at:"), sdSpin_);
  form->addRow(tr("Morph:"), morphRow);
  form->addRow(QString(), tpsBox_);
  form->addRow(tr("Colour by:"), fieldCombo_);
  form->addRow(tr("Colour map:"), mapCombo_);
  form->addRow(tr("Range:"), rangeRow);
  form->addRow(QString(), edgesBox_);
  form->addRow(QString(), gridBox_);
  form->addRow(QString(), lodBox_);
  form->addRow(caption_);

  auto* dock = new QDockWidget(tr("Results"), this);
  dock->setObjectName(QStringLiteral("resultsControls"));
  dock->setWidget(panel);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  auto changed = [this] { optionsChanged(); };
  connect(shapeCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(specimenCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(componentSpin_, &QSpinBox::valueChanged, this, changed);
  connect(sdSpin_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(morphSlider_, &QSlider::valueChanged, this, changed);
  connect(tpsBox_, &QCheckBox::toggled, this, changed);
  connect(fieldCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(mapCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(autoRangeBox_, &QCheckBox::toggled, this, [this](bool automatic) {
    lowSpin_->setEnabled(!automatic);
    highSpin_->setEnabled(!automatic);
    optionsChanged();
  });
  connect(lowSpin_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(highSpin_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(edgesBox_, &QCheckBox::toggled, this, [this](bool edges) {
    viz::SurfaceStyle style;
    style.showEdges = edges;
    if (mainSurface_) mainView_->view().setStyle(*mainSurface_, style);
    if (tpsSurface_) tpsView_->view().setStyle(*tpsSurface_, style);
    mainView_->refresh();
    if (tpsView_->isVisible()) tpsView_->refresh();
  });
  connect(gridBox_, &QCheckBox::toggled, this, [this] { showShape(/*rebuild=*/false); });
  connect(lodBox_, &QCheckBox::toggled, this, [this] { showShape(/*rebuild=*/false); });
  connect(playButton_, &QPushButton::toggled, this, &ResultsWindow::setPlaying);

  pcaPanel_ = new PcaScatterPanel;
  auto* pcaDock = new QDockWidget(tr("PCA Scores"), this);
  pcaDock->setObjectName(QStringLiteral("pcaScores"));
  pcaDock->setWidget(pcaPanel_);
  pcaDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, pcaDock);
  connect(pcaPanel_, &PcaScatterPanel::specimenClicked, this, &ResultsWindow::showSpecimen);
}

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
  setPlaying(false);
  model_ = std::move(model);
  overlays_.clear(mainView_->view());
  mainView_->view().clear();
  tpsView_->view().clear();
  mainSurface_.reset();
  tpsSurface_.reset();
  fieldShown_.reset();
  overlaysShown_ = {};
  syncControlsFromModel();
  pcaPanel_->setScores(model_->folder().pca);
  setWindowTitle(tr("%1 — Results — MorphoSphere").arg(QDir(folder).dirName()));
  showShape(/*rebuild=*/true);
  mainView_->view().resetCamera();
  tpsView_->view().resetCamera();
  mainView_->refresh();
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
  sdSpin_->setValue(o.standardDeviations);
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
  o.standardDeviations = sdSpin_->value();
  o.t = static_cast<double>(morphSlider_->value()) / kSliderSteps;
  o.field = static_cast<ResultsField>(fieldCombo_->currentData().toInt());
  const int map = mapCombo_->currentData().toInt();
  o.colorMap = map < 0 ? std::nullopt : std::optional<viz::ColorMap>(static_cast<viz::ColorMap>(map));
  o.rangeLow = autoRangeBox_->isChecked() ? std::nullopt : std::optional<double>(lowSpin_->value());
  o.rangeHigh = autoRangeBox_->isChecked() ? std::nullopt : std::optional<double>(highSpin_->value());
  const bool rebuild = !model_->sameMeshAs(o) || o.shape != model_->options().shape;
  try {
    model_->setOptions(o);
  } catch (const ms::Error& e) {
    caption_->setText(QString::fromStdString(e.what()));
    syncControlsFromModel();
    return;
  }
  showShape(rebuild);
}

void ResultsWindow::showShape(bool rebuild) {
  if (!model_) return;
  const ResultsViewOptions& o = model_->options();
  const bool morph = o.shape == ResultsShape::GroupMorph;
  specimenCombo_->setEnabled(o.shape == ResultsShape::Specimen || o.shape == ResultsShape::SpecimenSphere);
  componentSpin_->setEnabled(o.shape == ResultsShape::PcShape);
  sdSpin_->setEnabled(o.shape == ResultsShape::PcShape);
  morphSlider_->setEnabled(morph);
  playButton_->setEnabled(morph);
  morphLabel_->setText(QStringLiteral("t = %1").arg(o.t, 0, 'f', 3));
  std::optional<int> selected;
  if (o.shape == ResultsShape::Specimen || o.shape == ResultsShape::SpecimenSphere) {
    const auto& ids = model_->folder().pca.ids;
    const auto it = std::find(ids.begin(), ids.end(), o.specimen);
    if (it != ids.end()) selected = static_cast<int>(it - ids.begin());
  }
  pcaPanel_->plot().setSelected(selected);
  try {
    viz::SurfaceStyle style;
    style.showEdges = edgesBox_->isChecked();
    viz::SceneView& view = mainView_->view();
    if (rebuild) {
      overlays_.clear(view);
      overlaysShown_ = {};
      if (mainSurface_) view.removeSurface(*mainSurface_);
      if (tpsSurface_) tpsView_->view().removeSurface(*tpsSurface_);
      mainSurface_.reset();
      tpsSurface_.reset();
    }
    const TriangleMesh& mesh = model_->mesh();
    QElapsedTimer update;
    update.start();
    mainSurface_ = showPositions(view, mainSurface_, mesh, model_->positions(), style);
    // Grid and LOD lines on the icosphere-connected shapes; they follow the surface in place.
    OverlayOptions overlays;
    const bool icosphere = o.shape != ResultsShape::SpecimenSphere;
    gridBox_->setEnabled(icosphere);
    lodBox_->setEnabled(icosphere);
    overlays.grid = icosphere && gridBox_->isChecked();
    overlays.lod = icosphere && lodBox_->isChecked();
    const int level = model_->folder().report.value("sampling_level", 7);
    if (overlays.grid != overlaysShown_.grid || overlays.lod != overlaysShown_.lod) {
      overlays_.show(view, view.surfaceMesh(*mainSurface_), level, overlays);
      overlaysShown_ = overlays;
    } else {
      overlays_.update(view, view.surfaceMesh(*mainSurface_).vertices);
    }
    lastUpdateMs_ = static_cast<double>(update.nsecsElapsed()) * 1e-6;
    const auto field = model_->field();
    if (field && (rebuild || !fieldShown_ || *fieldShown_ != o.field || o.colorMap != mapShown_)) {
      viz::ScalarColoring coloring;
      coloring.name = field->title;
      coloring.units = field->units;
      coloring.values = field->values;
      coloring.map = o.colorMap.value_or(field->signedField ? viz::ColorMap::CoolWarm : viz::ColorMap::Viridis);
      coloring.symmetricAroundZero = field->signedField;
      view.setScalars(*mainSurface_, coloring);
      fieldRange_ = automaticRange(field->values, field->signedField);
    } else if (!field && fieldShown_) {
      view.clearScalars(*mainSurface_);
    }
    fieldShown_ = field ? std::optional<ResultsField>(o.field) : std::nullopt;
    mapShown_ = o.colorMap;
    if (field) {
      const double low = o.rangeLow.value_or(fieldRange_.first);
      const double high = o.rangeHigh.value_or(fieldRange_.second);
      if (low < high) view.setScalarRange(*mainSurface_, low, high);
      if (!o.rangeLow) {
        // Automatic: show the range in use, as the start of a typed one.
        const bool wasSyncing = syncing_;
        syncing_ = true;
        lowSpin_->setValue(fieldRange_.first);
        highSpin_->setValue(fieldRange_.second);
        syncing_ = wasSyncing;
      }
    }
    const bool tps = morph && tpsBox_->isChecked() && model_->hasComparison();
    tpsView_->setVisible(tps);
    if (tps) {
      const bool first = !tpsSurface_;
      tpsSurface_ = showPositions(tpsView_->view(), tpsSurface_, mesh, model_->tpsPositions(), style);
      if (first) tpsView_->view().setCamera(view.camera());
      tpsView_->refresh();
    }
    QString caption = QString::fromStdString(model_->caption());
    if (field) {
      caption += tr("\nColour: %1%2, lengths of the unit-volume Procrustes shapes.")
                     .arg(QString::fromStdString(field->title))
                     .arg(o.field == ResultsField::NormalDisplacement ? tr(" (+ outward)")
                          : o.field == ResultsField::LogAreaRatio    ? tr(" (+ expands)")
                                                                     : QString());
    }
    caption_->setText(caption);
    // A new kind of shape (e.g. a specimen's remesh, in its own coordinates): bring it into view.
    if (rebuild) {
      view.resetCamera();
      if (tps) tpsView_->view().setCamera(view.camera());
    }
  } catch (const ms::Error& e) {
    caption_->setText(QString::fromStdString(e.what()));
  }
  QElapsedTimer render;
  render.start();
  mainView_->refresh();
  lastRenderMs_ = static_cast<double>(render.nsecsElapsed()) * 1e-6;
  emit shown();
}

bool ResultsWindow::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (type == QEvent::MouseMove || type == QEvent::Wheel || type == QEvent::MouseButtonRelease) {
    SceneWidget* from = watched == tpsView_ ? tpsView_ : mainView_;
    SceneWidget* to = from == mainView_ ? tpsView_ : mainView_;
    // After the widget has handled the event (and so moved its camera).
    QMetaObject::invokeMethod(this, [this, from, to] { linkCamera(*from, *to); }, Qt::QueuedConnection);
  }
  return QMainWindow::eventFilter(watched, event);
}

void ResultsWindow::linkCamera(SceneWidget& from, SceneWidget& to) {
  if (!to.isVisible()) return;
  to.view().setCamera(from.view().camera());
  to.refresh();
}

const std::vector<Vec3>& ResultsWindow::shownPositions() const {
  static const std::vector<Vec3> none;
  return mainSurface_ ? mainView_->view().surfaceMesh(*mainSurface_).vertices : none;
}

void ResultsWindow::setMorphT(double t) { morphSlider_->setValue(static_cast<int>(std::clamp(t, 0.0, 1.0) * kSliderSteps + 0.5)); }

void ResultsWindow::setPlaying(bool playing) {
  if (playing == playTimer_.isActive()) return;
  playButton_->setChecked(playing);
  playButton_->setText(playing ? tr("Pause") : tr("Play"));
  if (playing) {
    playClock_.start();
    fpsClock_.start();
    framesThisSecond_ = 0;
    playTimer_.start();
  } else {
    playTimer_.stop();
  }
}

void ResultsWindow::advancePlayback() {
  // t follows the clock (ping-pong), so slow frames skip ahead instead of slowing the morph down.
  const double dt = playClock_.restart() / 1000.0 / kSweepSeconds;
  double t = static_cast<double>(morphSlider_->value()) / kSliderSteps + playDirection_ * dt;
  if (t >= 1.0 || t <= 0.0) {
    t = std::clamp(t, 0.0, 1.0);
    playDirection_ = -playDirection_;
  }
  setMorphT(t);
  ++framesThisSecond_;
  if (fpsClock_.elapsed() >= 1000) {
    playbackFps_ = framesThisSecond_ * 1000.0 / static_cast<double>(fpsClock_.restart());
    framesThisSecond_ = 0;
  }
}

void ResultsWindow::exportFigure(const FigureRequest& request) {
  const SceneWidget& widget = request.view == FigureRequest::View::Tps ? *tpsView_ : *mainView_;
  viz::FigureOutput out;
  out.path = request.path.toStdString();
  out.width = request.width;
  out.height = request.height;
  out.format = figureFormat(request.format);
  out.transparentBackground = request.transparentBackground;
  const_cast<SceneWidget&>(widget).view().exportFigure(out);
}

void ResultsWindow::exportMorphFrames(const QString& folder, int frames, int width, int height) {
  if (!model_ || !model_->hasComparison()) throw InvalidInputError("These results have no group morph to export.");
  if (frames < 2) throw InvalidInputError("A morph animation needs at least two frames.");
  std::filesystem::create_directories(folder.toStdString());
  const double keep = model_->options().t;
  for (int i = 0; i < frames; ++i) {
    setMorphT(static_cast<double>(i) / (frames - 1));
    FigureRequest frame;
    frame.path = QStringLiteral("%1/morph_%2.png").arg(folder).arg(i, 4, 10, QLatin1Char('0'));
    frame.width = width;
    frame.height = height;
    exportFigure(frame);
  }
  setMorphT(keep);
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
  if (!model_ || !mainSurface_) throw InvalidInputError("No results surface is shown.");
  TriangleMesh mesh;
  mesh.vertices = shownPositions();
  mesh.triangles = model_->mesh().triangles;
  writePly(path.toStdString(), mesh);
}

}  // namespace ms::gui
