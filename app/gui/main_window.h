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
#include "app/gui/project_actions.h"
#include "app/gui/project_document.h"
#include "app/gui/recovery.h"
#include "app/gui/scene_widget.h"
#include "app/gui/specimen_model.h"
#include "app/gui/specimen_view.h"
#include "app/gui/task_runner.h"
#include "app/gui/template_panel.h"

class QLabel;
class QTableView;
class QTextBrowser;
class QUndoStack;

namespace ms::gui {

class TaskStatus;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  // batch: errors go to stderr instead of message boxes, nothing asks (for --screenshot and scripted runs).
  explicit MainWindow(bool batch = false, QWidget* parent = nullptr);
  ~MainWindow() override;

  void reportError(const QString& title, const QString& message);
  int errorCount() const { return errorCount_; }

  AppContext& context() { return *context_; }
  ProjectDocument& document() { return document_; }
  AnnotationSelection& selection() { return selection_; }
  AnnotationController& annotation() { return *annotation_; }
  AnnotationPanel& annotationPanel() { return *annotationPanel_; }
  TemplatePanel& templatePanel() { return *templatePanel_; }
  AutosaveController& autosave() { return *autosave_; }
  ProjectSession& session() { return *session_; }
  SpecimenView& specimenView() { return *specimenView_; }
  SceneWidget& scene() { return *scene_; }
  SpecimenModel& specimens() { return document_.specimens(); }
  QUndoStack& undoStack() { return document_.undoStack(); }
  TaskRunner& tasks() { return tasks_; }
  QTableView& specimenTable() { return *specimenTable_; }
  int currentRow() const { return selection_.specimen(); }
  // The 3D view's rectangle in window coordinates (device-independent pixels).
  QRect sceneRectInWindow() const;
  void selectRow(int row);

  // The project session's work (also reached through the menus; project_actions.h).
  void openFiles(const QStringList& paths) { session_->openFiles(paths); }
  bool saveTo(const QString& file) { return session_->saveTo(file); }
  bool save() { return session_->save(); }
  void newProject() { session_->newProject(); }
  bool maybeKeepChanges() { return session_->maybeKeepChanges(); }
  void offerRecovery() { session_->offerRecovery(); }
  void recover(const Recovery& recovery) { session_->recover(recovery); }
  void setColorBy(const std::string& field);

  // A sensible first size on this screen, or the remembered geometry.
  void restoreWindowGeometry();

signals:
  void currentSpecimenChanged(int row);  // -1: none
  void projectOpened(const QString& path);  // a project file was opened (its specimens load in the background)

protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildMenus();
  void buildDocks();
  void connectDocument();
  void updateTitle();
  void handleTaskError(const QString& title, std::exception_ptr error);

  bool batch_;
  bool docksSized_ = false;
  int errorCount_ = 0;
  ProjectDocument document_;
  AnnotationSelection selection_;
  TaskRunner tasks_;
  SceneWidget* scene_ = nullptr;
  QTextBrowser* reportView_ = nullptr;
  QLabel* meshInfo_ = nullptr;
  std::unique_ptr<SpecimenView> specimenView_;
  std::unique_ptr<AppContext> context_;
  std::unique_ptr<AnnotationController> annotation_;
  std::unique_ptr<AutosaveController> autosave_;
  std::unique_ptr<ProjectSession> session_;
  AnnotationPanel* annotationPanel_ = nullptr;
  TemplatePanel* templatePanel_ = nullptr;
  QTableView* specimenTable_ = nullptr;
  TaskStatus* taskStatus_ = nullptr;
};

}  // namespace ms::gui
