#pragma once
// The results of a run: the 3D view of the chosen shape (group morph, PC shape, specimen, its
// sphere) with the TPS morph beside it, the controls (morph slider with play/pause, shape, colour
// field, map and range), the run report and the export actions. The shapes come from
// ResultsViewModel (Qt-free); this window only lays out widgets and forwards their values.
#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <memory>
#include <optional>

#include "app/gui/results/export_figure_dialog.h"
#include "app/gui/results/results_overlays.h"
#include "app/gui/results/results_view_model.h"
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
  // The vertex positions the main view's surface holds (the rendered points), empty before results.
  const std::vector<Vec3>& shownPositions() const;
  void setMorphT(double t);     // moves the slider (and so the view)
  void setPlaying(bool playing);
  bool playing() const { return playTimer_.isActive(); }
  // Frames shown per second while playing (the last second measured), 0 before.
  double playbackFps() const { return playbackFps_; }
  // The last frame's cost: new positions computed and written into the surface in place, and the render.
  double lastUpdateMs() const { return lastUpdateMs_; }
  double lastRenderMs() const { return lastRenderMs_; }

  // Exports (also used by the menus and tests).
  void exportFigure(const FigureRequest& request);
  void exportMorphFrames(const QString& folder, int frames, int width, int height);
  void exportScoresCsv(const QString& path) const;
  void exportShownSurfacePly(const QString& path) const;

signals:
  void shown();  // after every change of the view

protected:
  // Camera moves in either 3D view are copied to the other (the TPS and consistent morphs side by side).
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void buildControls();
  void buildMenus();
  void optionsChanged();
  void showShape(bool rebuild);
  void syncControlsFromModel();
  void advancePlayback();
  void linkCamera(SceneWidget& from, SceneWidget& to);

  std::unique_ptr<ResultsViewModel> model_;
  SceneWidget* mainView_ = nullptr;
  SceneWidget* tpsView_ = nullptr;
  std::optional<int> mainSurface_, tpsSurface_;  // SceneView::SurfaceId
  std::optional<ResultsField> fieldShown_;
  std::optional<viz::ColorMap> mapShown_;
  std::pair<double, double> fieldRange_{0.0, 1.0};
  QComboBox* shapeCombo_ = nullptr;
  QComboBox* specimenCombo_ = nullptr;
  QSpinBox* componentSpin_ = nullptr;
  QDoubleSpinBox* sdSpin_ = nullptr;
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
  ResultsOverlays overlays_;
  OverlayOptions overlaysShown_;
  QLabel* caption_ = nullptr;
  PcaScatterPanel* pcaPanel_ = nullptr;
  bool syncing_ = false;
  QTimer playTimer_;
  QElapsedTimer playClock_;
  double playDirection_ = 1.0;
  int framesThisSecond_ = 0;
  QElapsedTimer fpsClock_;
  double playbackFps_ = 0.0;
  double lastUpdateMs_ = 0.0;
  double lastRenderMs_ = 0.0;
};

}  // namespace ms::gui
