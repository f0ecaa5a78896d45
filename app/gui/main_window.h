#pragma once
// The main window: specimen list and check report docks around the 3D view; long work runs in
// the TaskRunner with a progress bar and Cancel button in the status bar.
#include <QMainWindow>
#include <QStringList>
#include <string>

#include "app/gui/scene_widget.h"
#include "app/gui/specimen_model.h"
#include "app/gui/task_runner.h"

class QActionGroup;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTableView;
class QTextBrowser;
class QUndoStack;

namespace ms::gui {

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  // batch: errors go to stderr instead of message boxes (for --screenshot and scripted runs).
  explicit MainWindow(bool batch = false, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Meshes and projects (".json"), loaded in the background; errors reported when they happen.
  void openFiles(const QStringList& paths);
  void reportError(const QString& title, const QString& message);
  int errorCount() const { return errorCount_; }

  SceneWidget& scene() { return *scene_; }
  SpecimenModel& specimens() { return model_; }
  QUndoStack& undoStack() { return *undoStack_; }
  TaskRunner& tasks() { return tasks_; }
  int currentRow() const { return currentRow_; }
  QString lastFolder() const { return lastFolder_; }
  void setShowEdges(bool show);
  // Colours the shown surface by the named vertex field when the specimen has it ("" = solid).
  void setColorBy(const std::string& field);
  // The 3D view's rectangle in window coordinates (device-independent pixels).
  QRect sceneRectInWindow() const;
  // Shows a surface that is not (yet) in the list, e.g. a prepared one, with its report.
  void showPreview(const QString& reportHtml, const TriangleMesh& mesh, const viz::ScalarColoring& coloring);

signals:
  void currentSpecimenChanged(int row);  // -1: none
  void projectOpened(const QString& path);  // a project file was opened (its specimens load in the background)

private:
  void buildMenus();
  void buildDocks();
  void buildStatusBar();
  void selectRow(int row);
  void showCurrentSpecimen(bool fitCamera = true);
  void rebuildColorMenu();
  void handleTaskError(const QString& title, std::exception_ptr error);

  bool batch_;
  int errorCount_ = 0;
  int currentRow_ = -1;
  bool showEdges_ = false;
  std::string colorBy_;
  QMenu* colorMenu_ = nullptr;
  QActionGroup* colorGroup_ = nullptr;
  QString lastFolder_;
  SpecimenModel model_;
  TaskRunner tasks_;
  QUndoStack* undoStack_ = nullptr;
  SceneWidget* scene_ = nullptr;
  QTableView* specimenTable_ = nullptr;
  QTextBrowser* reportView_ = nullptr;
  QLabel* meshInfo_ = nullptr;
  QProgressBar* progressBar_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
};

}  // namespace ms::gui
