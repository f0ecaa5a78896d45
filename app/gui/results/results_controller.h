#pragma once
// The results half of the main window: the Analysis dock (run, progress, report), the results
// window, and the Analysis and Results menus (run, open a results folder, recent folders, export).
// Settings that outlive a session (recent results folders, last folders, the results window's
// layout) go through QSettings.
#include <QObject>
#include <QString>
#include <QStringList>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace ms::gui {

class AnalysisPanel;
class ResultsWindow;

class ResultsController : public QObject {
  Q_OBJECT
public:
  // Adds the dock and menus to `window` (before its Help menu when there is one).
  explicit ResultsController(QMainWindow& window);
  ~ResultsController() override;

  AnalysisPanel& analysis() { return *panel_; }
  ResultsWindow& results() { return *results_; }
  // Opens a results folder in the results window; errors are reported to the user (or stderr in batch).
  bool openResults(const QString& folder);
  void setBatch(bool batch) { batch_ = batch; }

  // Export > Morph Animation… after its questions: `frames` frames (1280 × 960) into `folder` with
  // a window-modal progress dialog whose Cancel stops the export within a frame (nothing is left
  // behind). Rendering stays on the GUI thread (OpenGL); the window repaints between frames.
  // Reports the outcome in the status bar (an error also in a message box).
  enum class AnimationExport { Written, Cancelled, Failed };
  AnimationExport exportMorphAnimation(const QString& folder, int frames);

public slots:
  void setProjectFile(const QString& path);

private:
  void buildMenus();
  void rebuildRecentMenu();
  void report(const QString& title, const QString& message);
  QString askSavePath(const QString& title, const QString& filter, const QString& suffix);

  QMainWindow& window_;
  AnalysisPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
  ResultsWindow* results_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  bool batch_ = false;
};

}  // namespace ms::gui
