#pragma once
// The main window: layout only. The 3D view in the centre; specimens and check report on the
// left; landmarks and template on the right; long work in the TaskRunner with a progress bar and
// Cancel in the status bar. The document, the selection and the actions live in their own objects.
#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <string>

#include "app/gui/annotation_controller.h"
#include "app/gui/annotation_panel.h"
#include "app/gui/annotation_selection.h"
#include "app/gui/app_context.h"
#include "app/gui/project_document.h"
#include "app/gui/recovery.h"
#include "app/gui/scene_widget.h"
#include "app/gui/specimen_model.h"
#include "app/gui/task_runner.h"
#include "app/gui/template_panel.h"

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
  // batch: errors go to stderr instead of message boxes, nothing asks (for --screenshot and scripted runs).
  explicit MainWindow(bool batch = false, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Projects (".json") replace the document (asking first when it has unsaved changes); meshes are
  // added to it. Loaded in the background; errors reported when they happen.
  void openFiles(const QStringList& paths);
  void reportError(const QString& title, const QString& message);
  int errorCount() const { return errorCount_; }

  AppContext& context() { return *context_; }
  ProjectDocument& document() { return document_; }
  AnnotationSelection& selection() { return selection_; }
  AnnotationController& annotation() { return *annotation_; }
  AnnotationPanel& annotationPanel() { return *annotationPanel_; }
  TemplatePanel& templatePanel() { return *templatePanel_; }
  AutosaveController& autosave() { return *autosave_; }
  SceneWidget& scene() { return *scene_; }
  SpecimenModel& specimens() { return document_.specimens(); }
  QUndoStack& undoStack() { return document_.undoStack(); }
  TaskRunner& tasks() { return tasks_; }
  QTableView& specimenTable() { return *specimenTable_; }
  int currentRow() const { return selection_.specimen(); }
  QString lastFolder() const { return lastFolder_; }
  void setShowEdges(bool show);
  // Colours the shown surface by the named vertex field when the specimen has it ("" = solid).
  void setColorBy(const std::string& field);
  // The 3D view's rectangle in window coordinates (device-independent pixels).
  QRect sceneRectInWindow() const;
  // Shows a surface that is not (yet) in the list, e.g. a prepared one, with its report.
  void showPreview(const QString& reportHtml, const TriangleMesh& mesh, const viz::ScalarColoring& coloring);
  void selectRow(int row);

  // Project actions (also reached through the menus).
  bool saveTo(const QString& file);  // false (reported) when it failed
  bool save();                       // Save As when untitled
  bool saveAs();
  void newProject();
  // False when the user cancelled; true when the document is saved, discarded or unchanged.
  bool maybeKeepChanges();
  // Offers each pending recovery file (message box); recover() restores one without asking.
  void offerRecovery();
  void recover(const Recovery& recovery);

  // A sensible first size on this screen, or the remembered geometry.
  void restoreWindowGeometry();

signals:
  void currentSpecimenChanged(int row);  // -1: none

protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildMenus();
  void buildDocks();
  void buildStatusBar();
  void showCurrentSpecimen(bool fitCamera = true);
  void rebuildColorMenu();
  void rebuildRecentMenu();
  void rememberRecent(const QString& file);
  void updateTitle();
  void handleTaskError(const QString& title, std::exception_ptr error);

  bool batch_;
  bool docksSized_ = false;
  int errorCount_ = 0;
  bool showEdges_ = false;
  std::string colorBy_;
  QMenu* colorMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QActionGroup* colorGroup_ = nullptr;
  QString lastFolder_;
  ProjectDocument document_;
  AnnotationSelection selection_;
  TaskRunner tasks_;
  SceneWidget* scene_ = nullptr;
  std::unique_ptr<AppContext> context_;
  std::unique_ptr<AnnotationController> annotation_;
  std::unique_ptr<AutosaveController> autosave_;
  AnnotationPanel* annotationPanel_ = nullptr;
  TemplatePanel* templatePanel_ = nullptr;
  QTableView* specimenTable_ = nullptr;
  QTextBrowser* reportView_ = nullptr;
  QLabel* meshInfo_ = nullptr;
  QProgressBar* progressBar_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
};

}  // namespace ms::gui
