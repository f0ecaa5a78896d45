// The results window's control dock (what to show, morph, colour, grid, texture, arrows), built
// once; results_window.cpp reacts to it.
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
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

#include "app/gui/results/pca_scatter_widget.h"
#include "app/gui/results/results_window.h"
#include "app/gui/scene_widget.h"

namespace ms::gui {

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
  // mean + k·sd·v of the chosen PC, k from −3 to +3 in tenths.
  sdSlider_ = new QSlider(Qt::Horizontal);
  sdSlider_->setObjectName(QStringLiteral("pcShapeSlider"));
  sdSlider_->setRange(-kSdSteps, kSdSteps);
  sdLabel_ = new QLabel;
  sdLabel_->setMinimumWidth(sdLabel_->fontMetrics().horizontalAdvance(QStringLiteral("+3.0 SD")));
  auto* sdRow = new QHBoxLayout;
  sdRow->addWidget(sdSlider_, 1);
  sdRow->addWidget(sdLabel_);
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
  tpsBox_ = new QCheckBox(tr("TPS morph below (same t)"));
  tpsBox_->setObjectName(QStringLiteral("tpsBeside"));
  fieldCombo_ = new QComboBox;
  fieldCombo_->setObjectName(QStringLiteral("resultsField"));
  for (ResultsField f : {ResultsField::None, ResultsField::NormalDisplacement, ResultsField::TangentialDisplacement,
                         ResultsField::LogAreaRatio})
    fieldCombo_->addItem(tr(resultsFieldName(f)), static_cast<int>(f));
  mapCombo_ = new QComboBox;
  mapCombo_->addItem(tr("Automatic (as render: green-red, purple-yellow, viridis)"), -1);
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
  gridBox_ = new QCheckBox(tr("Spherical grid"));
  gridBox_->setObjectName(QStringLiteral("resultsGrid"));
  gridBox_->setChecked(true);
  gridBox_->setToolTip(tr("The coordinate grid of the consistent parameterization, carried onto the surface."));
  gridSpacingSpin_ = new QDoubleSpinBox;
  gridSpacingSpin_->setObjectName(QStringLiteral("resultsGridSpacing"));
  gridSpacingSpin_->setRange(2.0, 90.0);
  gridSpacingSpin_->setDecimals(0);
  gridSpacingSpin_->setValue(15.0);
  gridSpacingSpin_->setSuffix(QStringLiteral("°"));
  gridFamilyCombo_ = new QComboBox;
  gridFamilyCombo_->setObjectName(QStringLiteral("resultsGridFamilies"));
  gridFamilyCombo_->addItem(tr("both"), static_cast<int>(viz::GridFamilies::Both));
  gridFamilyCombo_->addItem(tr("parallels (θ)"), static_cast<int>(viz::GridFamilies::Theta));
  gridFamilyCombo_->addItem(tr("meridians (φ)"), static_cast<int>(viz::GridFamilies::Phi));
  auto* gridRow = new QHBoxLayout;
  gridRow->addWidget(gridBox_);
  gridRow->addWidget(gridSpacingSpin_);
  gridRow->addWidget(gridFamilyCombo_);
  textureCombo_ = new QComboBox;
  textureCombo_->setObjectName(QStringLiteral("resultsTexture"));
  textureCombo_->addItem(tr("None"), static_cast<int>(SurfaceTexture::None));
  textureCombo_->addItem(tr("Checkerboard"), static_cast<int>(SurfaceTexture::Checkerboard));
  textureCombo_->addItem(tr("Graticule (10°)"), static_cast<int>(SurfaceTexture::Graticule));
  textureCombo_->addItem(tr("Camera-fixed grid"), static_cast<int>(SurfaceTexture::CameraFixedGrid));
  textureCombo_->setToolTip(tr("An image on the sphere map (u = φ/2π, v = θ/π); the camera-fixed grid keeps its "
                               "poles at the top and bottom of the screen as you turn the shape."));
  lodBox_ = new QCheckBox(tr("LOD wireframe (level 3)"));
  lodBox_->setObjectName(QStringLiteral("resultsLod"));
  lodBox_->setToolTip(tr("The edges of the level-3 icosphere drawn through the remesh."));
  arrowsBox_ = new QCheckBox(tr("Arrows"));
  arrowsBox_->setObjectName(QStringLiteral("resultsArrows"));
  arrowsBox_->setToolTip(tr("The tangential displacement of the comparison, at the vertices of an icosphere level."));
  arrowDensitySpin_ = new QSpinBox;
  arrowDensitySpin_->setObjectName(QStringLiteral("resultsArrowDensity"));
  arrowDensitySpin_->setRange(1, 5);
  arrowDensitySpin_->setValue(3);
  arrowDensitySpin_->setPrefix(tr("level "));
  arrowDensitySpin_->setToolTip(tr("Density: one arrow at each vertex of this icosphere level (10·4^L + 2)."));
  arrowScaleSpin_ = new QDoubleSpinBox;
  arrowScaleSpin_->setObjectName(QStringLiteral("resultsArrowScale"));
  arrowScaleSpin_->setRange(0.5, 30.0);
  arrowScaleSpin_->setDecimals(1);
  arrowScaleSpin_->setValue(7.0);
  arrowScaleSpin_->setSuffix(QStringLiteral(" %"));
  arrowScaleSpin_->setToolTip(tr("Scale: the longest arrow as a percentage of the shape's size."));
  auto* arrowRow = new QHBoxLayout;
  arrowRow->addWidget(arrowsBox_);
  arrowRow->addWidget(arrowDensitySpin_);
  arrowRow->addWidget(arrowScaleSpin_);
  caption_ = new QLabel;
  caption_->setObjectName(QStringLiteral("resultsCaption"));
  caption_->setWordWrap(true);

  auto* form = new QFormLayout(panel);
  form->addRow(tr("Show:"), shapeCombo_);
  form->addRow(tr("Specimen:"), specimenCombo_);
  form->addRow(tr("Component:"), componentSpin_);
  form->addRow(tr("Shape at:"), sdRow);
  form->addRow(tr("Morph:"), morphRow);
  form->addRow(QString(), tpsBox_);
  form->addRow(tr("Colour by:"), fieldCombo_);
  form->addRow(tr("Colour map:"), mapCombo_);
  form->addRow(tr("Range:"), rangeRow);
  form->addRow(tr("Grid:"), gridRow);
  form->addRow(tr("Texture:"), textureCombo_);
  form->addRow(tr("Tangential:"), arrowRow);
  form->addRow(QString(), lodBox_);
  form->addRow(QString(), edgesBox_);
  form->addRow(caption_);
  // Scrolls on a small screen rather than making the window taller than it.
  auto* scroll = new QScrollArea;
  scroll->setWidget(panel);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // As wide as the controls need (nothing clipped), scrolling only vertically on a small screen.
  scroll->setMinimumWidth(panel->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width());

  auto* dock = new QDockWidget(tr("Results"), this);
  dock->setObjectName(QStringLiteral("resultsControls"));
  dock->setWidget(scroll);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  auto changed = [this] { optionsChanged(); };
  connect(shapeCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(specimenCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(componentSpin_, &QSpinBox::valueChanged, this, changed);
  connect(sdSlider_, &QSlider::valueChanged, this, changed);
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
  // The overlay choices are remembered between sessions, as the colour map is.
  {
    const QSettings settings;
    gridSpacingSpin_->setValue(settings.value(QStringLiteral("results/gridSpacing"), 15.0).toDouble());
    gridFamilyCombo_->setCurrentIndex(std::max(0, gridFamilyCombo_->findData(settings.value(
        QStringLiteral("results/gridFamilies"), static_cast<int>(viz::GridFamilies::Both)).toInt())));
    textureCombo_->setCurrentIndex(std::max(0, textureCombo_->findData(settings.value(QStringLiteral("results/texture"), 0).toInt())));
    arrowDensitySpin_->setValue(settings.value(QStringLiteral("results/arrowDensity"), 3).toInt());
    arrowScaleSpin_->setValue(settings.value(QStringLiteral("results/arrowScale"), 7.0).toDouble());
  }
  auto layers = [this] {
    QSettings settings;
    settings.setValue(QStringLiteral("results/gridSpacing"), gridSpacingSpin_->value());
    settings.setValue(QStringLiteral("results/gridFamilies"), gridFamilyCombo_->currentData().toInt());
    settings.setValue(QStringLiteral("results/texture"), textureCombo_->currentData().toInt());
    settings.setValue(QStringLiteral("results/arrowDensity"), arrowDensitySpin_->value());
    settings.setValue(QStringLiteral("results/arrowScale"), arrowScaleSpin_->value());
    layersChanged();
  };
  for (QCheckBox* box : {edgesBox_, gridBox_, lodBox_, arrowsBox_}) connect(box, &QCheckBox::toggled, this, layers);
  connect(gridSpacingSpin_, &QDoubleSpinBox::valueChanged, this, layers);
  connect(gridFamilyCombo_, &QComboBox::currentIndexChanged, this, layers);
  connect(textureCombo_, &QComboBox::currentIndexChanged, this, layers);
  connect(arrowDensitySpin_, &QSpinBox::valueChanged, this, layers);
  connect(arrowScaleSpin_, &QDoubleSpinBox::valueChanged, this, layers);
  connect(playButton_, &QPushButton::toggled, this, &ResultsWindow::setPlaying);
  for (QSlider* shapeSlider : {morphSlider_, sdSlider_}) {
    connect(shapeSlider, &QSlider::sliderPressed, this, &ResultsWindow::updateAnimating);
    connect(shapeSlider, &QSlider::sliderReleased, this, &ResultsWindow::updateAnimating);
  }

  pcaPanel_ = new PcaScatterPanel;
  auto* pcaDock = new QDockWidget(tr("PCA Scores"), this);
  pcaDock->setObjectName(QStringLiteral("pcaScores"));
  pcaDock->setWidget(pcaPanel_);
  pcaDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, pcaDock);
  connect(pcaPanel_, &PcaScatterPanel::specimenClicked, this, &ResultsWindow::showSpecimen);
}

}  // namespace ms::gui
