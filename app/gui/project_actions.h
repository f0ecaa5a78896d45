#pragma once
// The File menu's project work, out of the main window: open (projects replace the document,
// meshes are added, both loaded in the background), new, save, save as, the unsaved-changes
// question, recent projects and recovery after a crash. ProjectSession holds that state; the
// actions below are its menu entries.
#include <QObject>
#include <QString>
#include <QStringList>
#include <set>

#include "core/mesh/triangle_mesh.h"

#include "app/gui/context_action.h"

class QMenu;

namespace ms::gui {

class AutosaveController;
struct Recovery;

class ProjectSession : public QObject {
  Q_OBJECT
public:
  // batch: nothing asks (scripted runs, tests).
  ProjectSession(AppContext& context, AutosaveController& autosave, bool batch, QObject* parent = nullptr);

  // Projects (".json") replace the document (asking first when it has unsaved changes); meshes are
  // added to it. Loaded in the background; errors reported when they happen.
  void openFiles(const QStringList& paths);
  bool saveTo(const QString& file);  // false (reported) when it failed
  bool save();                       // Save As when untitled
  bool saveAs();
  void newProject();
  // False when the user cancelled; true when the document is saved, discarded or unchanged.
  bool maybeKeepChanges();
  // Offers each pending recovery file (message box); recover() restores one without asking.
  void offerRecovery();
  void recover(const Recovery& recovery);
  QString lastFolder() const { return lastFolder_; }
  // File > Open Recent: filled from the remembered projects, kept up to date.
  void setRecentMenu(QMenu* menu);

signals:
  void projectOpened(const QString& path);  // a project file was opened (its specimens load in the background)

private:
  // Meshes are shown as soon as they are read; their topology check runs next on the worker
  // (while the GUI thread uploads and draws) and its report is filled in when it ends.
  void checkUncheckedSurfaces();

  void rememberRecent(const QString& file);
  void rebuildRecentMenu();

  AppContext& context_;
  AutosaveController& autosave_;
  bool batch_;
  QString lastFolder_;
  QMenu* recentMenu_ = nullptr;
  std::set<const TriangleMesh*> checking_;
};

// File > New Project, Save, Save As: through the session.
class NewProjectAction : public ContextAction {
public:
  NewProjectAction(QAction* action, AppContext& context, ProjectSession& session);

protected:
  void onTriggered() override;

private:
  ProjectSession& session_;
};

class SaveAction : public ContextAction {
public:
  SaveAction(QAction* action, AppContext& context, ProjectSession& session, bool askName);

protected:
  void onTriggered() override;

private:
  ProjectSession& session_;
  bool askName_;
};

}  // namespace ms::gui
