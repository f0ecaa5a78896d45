#pragma once
// What actions, panels and dialogs work on, instead of the main window: the document, the
// selection, the 3D view and what it shows, the task runner and how to tell the user something.
#include <QString>
#include <QStringList>
#include <functional>

class QWidget;

namespace ms::gui {

class AnnotationSelection;
class ProjectDocument;
class SceneWidget;
class SpecimenView;
class TaskRunner;

struct AppContext {
  ProjectDocument& document;
  AnnotationSelection& selection;
  SceneWidget& scene;
  TaskRunner& tasks;
  QWidget* dialogParent;  // parent of dialogs and message boxes
  std::function<void(const QString& title, const QString& message)> reportError;
  std::function<void(const QString& message)> showStatus;
  std::function<void(const QStringList& files)> openFiles;  // meshes (added) and projects (opened)
  std::function<QString()> lastFolder;
  SpecimenView& specimenView;               // what the 3D view shows of the current specimen
  std::function<void(int row)> selectSpecimen;  // makes a row current in the specimen list (-1: none)
};

}  // namespace ms::gui
