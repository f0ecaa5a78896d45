#pragma once
// The results of a run: the 3D view of the chosen shape (group morph, PC shape, specimen, its
// sphere) with the TPS morph beside it in a second view whose camera follows the first, the controls
// (morph slider with play/pause, shape, colour field, map and range, grid, texture, LOD wireframe,
// arrows), the PCA panel and the export actions. What is shown comes from ResultsViewModel and the
// scenes from ResultsScene (viz/views, as `render` draws them; both Qt-free); this window only lays
// out widgets and forwards their values.
#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/gui/results/export_figure_dialog.h"
#include "app/gui/results/results_scene.h"
#include "app/gui/results/results_view_model.h"
#include "core/common/progress.h"
#include "viz/render/scene_view.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace ms::gui {

class SceneWidget;
class PcaScatterPanel;

class ResultsWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit ResultsWindow(QWidget* parent = nullptr);
  ~ResultsWindow() override;

  // Reads the folder (report, scores) and shows its first shape; throws ms::Error naming the problem.
  void openFolder(const QString& folder);
  bool hasResults() const { return model_ != nullptr; }
  ResultsViewModel* model() { return model_.get(); }
  SceneWidget& mainView() { return *mainView_; }
  SceneWidget& tpsView() { return *tpsView_; }
  PcaScatterPanel& pcaPanel() { return *pcaPanel_; }
  // Shows one specimen's remesh (as a click on its PCA point does).
  void showSpecimen(const QString& id);
  // The vertex positions the main view's surface holds (the rendered points, in the figures' canonical
  // pose), empty before results.
  const std::vector<Vec3>& shownPositions() const;
  ResultsScene* mainScene() { return mainScene_.get(); }
  ResultsScene* tpsScene() { return tpsScene_.get(); }
  void setMorphT(double t);     // moves the slider (and so the view)
  void setPlaying(bool playing);
  bool playing() const { return playTimer_.isActive(); }
  // Frames shown per second while playing (the last second measured), 0 before.
  double playbackFps() const { return playbackFps_; }
  // The last frame's cost: new positions computed and written into the surface in place, and the render.
  double lastUpdateMs() const { return lastUpdateMs_; }
  double lastRenderMs() const { return lastRenderMs_; }

  // Exports (also used by the menus and tests).
  bool hasPca() const;  // the results have PCA scores (Export > Figure… offers the scatter plot)
  // The main or TPS view as shown, or the PCA scatter of the components the PCA panel shows
  // (viz::renderFigure, as `render --view pca`).
  void exportFigure(const FigureRequest& request);
  // frame_0000.png ... and morph.ogv (and morph.mp4 with ffmpeg) into `folder` (new or empty) through
  // render's code; returns the files written. `progress` steps once per frame; a cancel throws
  // CancelledError and leaves no folder or file behind.
  std::vector<std::filesystem::path> exportMorphAnimation(const QString& folder, int frames, int width, int height,
                                                          const ms::Progress& progress = {});
  void exportScoresCsv(const QString& path) const;
  void exportShownSurfacePly(const QString& path) const;

signals:
  void shown();  // after every change of the view

protected:
  // Camera moves in either 3D view are copied to the other (the TPS and consistent morphs side by side).
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  static constexpr int kSliderSteps = 1000;  // the morph slider's steps over t in [0, 1]
  static constexpr int kSdSteps = 30;  // the PC shape slider: tenths of a standard deviation, ±3

  void buildControls();  // results_window_controls.cpp
  void buildMenus();
  void optionsChanged();
  void showShape(bool rebuild);
  void syncControlsFromModel();
  void advancePlayback();
  // The views draw large surfaces as their stand-ins while the shape animates (playing, or a shape
  // slider held down), whole again on the frame after (viz::SceneView::setAnimating).
  void updateAnimating();
  void linkCamera(SceneWidget& from, SceneWidget& to);
  SceneLayers layers() const;
  void fitCameras();
  void fitCamerasLater();
  SceneLayers tpsLayers() const;
  void layersChanged();
  void showSceneOf(const ResultsViewOptions& o, bool fitCamera);
  void colourSurface(const ResultsViewOptions& o, bool rebuilt);

  std::unique_ptr<ResultsViewModel> model_;
  SceneWidget* mainView_ = nullptr;
  SceneWidget* tpsView_ = nullptr;
  std::unique_ptr<ResultsScene> mainScene_, tpsScene_;
  std::optional<ResultsField> fieldShown_;
  std::optional<viz::ColorMap> mapShown_;
  std::pair<double, double> fieldRange_{0.0, 1.0};
  QComboBox* shapeCombo_ = nullptr;
  QComboBox* specimenCombo_ = nullptr;
  QSpinBox* componentSpin_ = nullptr;
  QSlider* sdSlider_ = nullptr;
  QLabel* sdLabel_ = nullptr;
  QSlider* morphSlider_ = nullptr;
  QLabel* morphLabel_ = nullptr;
  QPushButton* playButton_ = nullptr;
  QCheckBox* tpsBox_ = nullptr;
  QComboBox* fieldCombo_ = nullptr;
  QComboBox* mapCombo_ = nullptr;
  QCheckBox* autoRangeBox_ = nullptr;
  QDoubleSpinBox* lowSpin_ = nullptr;
  QDoubleSpinBox* highSpin_ = nullptr;
  QCheckBox* edgesBox_ = nullptr;
  QCheckBox* gridBox_ = nullptr;
  QCheckBox* lodBox_ = nullptr;
  QDoubleSpinBox* gridSpacingSpin_ = nullptr;
  QComboBox* gridFamilyCombo_ = nullptr;
  QComboBox* textureCombo_ = nullptr;
  QCheckBox* arrowsBox_ = nullptr;
  QSpinBox* arrowDensitySpin_ = nullptr;
  QDoubleSpinBox* arrowScaleSpin_ = nullptr;
  QLabel* caption_ = nullptr;
  PcaScatterPanel* pcaPanel_ = nullptr;
  bool syncing_ = false;
  bool sphereShown_ = false;
  bool cameraTouched_ = false;  // turned or zoomed by the user since the last framing  // the main scene shows a sphere map (another size than the shapes)
  QTimer playTimer_;
  bool animating_ = false;  // updateAnimating
  QElapsedTimer playClock_;
  double playT_ = 0.0;  // the morph's t while playing (the slider shows it to the step)
  double playDirection_ = 1.0;
  int framesThisSecond_ = 0;
  QElapsedTimer fpsClock_;
  double playbackFps_ = 0.0;
  double lastUpdateMs_ = 0.0;
  double lastRenderMs_ = 0.0;
};

}  // namespace ms::gui
