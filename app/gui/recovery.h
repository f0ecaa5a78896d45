#pragma once
// Crash recovery: while the document has unsaved changes, it is written every few seconds of
// change (atomically) to a recovery file in the application data folder, keyed by the project's
// path. A clean save or close removes it; a file left by a process that no longer runs is offered
// for recovery at the next start. Landmarks are kept as exact surface points with their state.
#include <QObject>
#include <QString>
#include <QTimer>
#include <filesystem>
#include <vector>

#include "app/gui/specimen.h"
#include "core/project/project.h"

namespace ms::gui {

class ProjectDocument;

struct RecoveredSpecimen {
  SpecimenEntry entry;  // id, mesh, group, landmark file (may be empty)
  bool landmarksModified = false;
  SpecimenPoints points;  // template order; triangles refer to the mesh at entry.mesh
};

struct Recovery {
  QString recoveryFile;
  Project project;  // file (may be empty: untitled), template, settings; specimens in `specimens`
  std::vector<RecoveredSpecimen> specimens;
  qint64 ownerProcess = 0;
  QString savedAt;  // ISO date and time
  int placedPoints = 0;
};

// The folder of recovery files (QStandardPaths::AppDataLocation/recovery).
QString recoveryFolder();
// The recovery file of a document saved as `projectFile` (empty: untitled, keyed by this process).
QString recoveryFileFor(const std::filesystem::path& projectFile);
void writeRecovery(const QString& recoveryFile, const ProjectDocument& document);
// Throws ms::Error naming the file when it cannot be read.
Recovery readRecovery(const QString& recoveryFile);
// Recovery files whose writing process is not running any more (crashed or killed), newest first.
std::vector<Recovery> pendingRecoveries();

// Writes the document's recovery file 2 s after the first of a burst of changes (so at most every
// 2 s while editing), removes it when the document becomes clean.
class AutosaveController : public QObject {
  Q_OBJECT
public:
  explicit AutosaveController(ProjectDocument& document, QObject* parent = nullptr);
  ~AutosaveController() override;
  void setIntervalMs(int ms) { timer_.setInterval(ms); }
  // Off: nothing is written (e.g. a scripted --screenshot run, whose edits are not the user's).
  void setEnabled(bool enabled);
  QString currentFile() const { return file_; }
  // Writes now (if modified) or removes the file (if clean).
  void flush();
  // The document was closed without saving on purpose: its recovery file goes.
  void discard();

signals:
  void failed(const QString& message);

private:
  ProjectDocument& document_;
  QTimer timer_;
  QString file_;
  bool enabled_ = true;
};

}  // namespace ms::gui
