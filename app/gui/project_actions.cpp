#include "app/gui/project_actions.h"

#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <filesystem>
#include <memory>

#include "app/gui/project_document.h"
#include "app/gui/recovery.h"
#include "app/gui/specimen_loading.h"
#include "app/gui/task_runner.h"
#include "core/common/errors.h"

namespace ms::gui {
namespace {

QString joinSentences(const std::vector<std::string>& sentences) {
  QStringList list;
  for (const std::string& s : sentences) list << QString::fromStdString(s);
  return list.join(QStringLiteral("\n\n"));
}

}  // namespace

ProjectSession::ProjectSession(AppContext& context, AutosaveController& autosave, bool batch, QObject* parent)
    : QObject(parent), context_(context), autosave_(autosave), batch_(batch) {
  // Added, undone-removed or redone specimens whose check has not run (or was not finished).
  // Queued: the check starts once the new surface is drawn, not beside its upload and first render
  // (on two cores those compete; the surface on screen first is the point).
  connect(&context.document.specimens(), &QAbstractItemModel::rowsInserted, this, [this] { checkUncheckedSurfaces(); },
          Qt::QueuedConnection);
}

void ProjectSession::checkUncheckedSurfaces() {
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;
  const SpecimenModel& model = context_.document.specimens();
  for (int i = 0; i < model.count(); ++i) {
    const Specimen& s = model.specimen(i);
    if (s.mesh && !s.report && checking_.insert(s.mesh.get()).second) meshes.push_back(s.mesh);
  }
  if (meshes.empty()) return;
  const QString title = meshes.size() == 1 ? tr("Checking the surface") : tr("Checking %1 surfaces").arg(meshes.size());
  context_.tasks.submit(title, [this, meshes](const ms::Progress& progress) {
    auto reports = std::make_shared<std::vector<TopologyReport>>();
    const double n = static_cast<double>(meshes.size());
    try {
      for (size_t k = 0; k < meshes.size(); ++k)
        reports->push_back(checkTopology(*meshes[k], {}, progress.sub(k / n, (k + 1) / n)));
    } catch (const ms::CancelledError&) {
      // Left "not checked yet"; the next added specimen (or reopening) checks them again.
      return TaskRunner::Apply([this, meshes] {
        for (const auto& mesh : meshes) checking_.erase(mesh.get());
        context_.showStatus(tr("Topology check cancelled: %1 surface(s) not checked.").arg(meshes.size()));
      });
    }
    return TaskRunner::Apply([this, meshes, reports] {
      SpecimenModel& specimens = context_.document.specimens();
      for (size_t k = 0; k < meshes.size(); ++k) {
        checking_.erase(meshes[k].get());
        for (int i = 0; i < specimens.count(); ++i)
          if (specimens.specimen(i).mesh == meshes[k] && !specimens.specimen(i).report) specimens.setReport(i, (*reports)[k]);
      }
    });
  });
}

void ProjectSession::openFiles(const QStringList& paths) {
  ProjectDocument& document = context_.document;
  std::vector<std::filesystem::path> meshes;
  for (const QString& path : paths) {
    const std::filesystem::path file = path.toStdString();
    lastFolder_ = QFileInfo(path).absolutePath();
    if (!isProjectFile(file)) {
      meshes.push_back(file);
      continue;
    }
    if (!maybeKeepChanges()) return;
    const QString name = QFileInfo(path).fileName();
    rememberRecent(QFileInfo(path).absoluteFilePath());
    emit projectOpened(QFileInfo(path).absoluteFilePath());
    context_.tasks.submit(tr("Opening project %1").arg(name), [this, &document, file](const ms::Progress& progress) {
      auto result = std::make_shared<SpecimenLoadResult>(loadProjectSpecimens(file, progress));
      return TaskRunner::Apply([this, &document, result] {
        document.reset(std::move(result->project), std::move(result->specimens));
        if (!result->failures.empty())
          context_.reportError(tr("Some specimens could not be read"), joinSentences(result->failures));
      });
    });
  }
  if (meshes.empty()) return;
  const QString title = meshes.size() == 1 ? tr("Opening %1").arg(QString::fromStdString(meshes.front().filename().string()))
                                           : tr("Opening %1 meshes").arg(meshes.size());
  context_.tasks.submit(title, [this, &document, meshes, title](const ms::Progress& progress) {
    auto result = std::make_shared<SpecimenLoadResult>(loadMeshSpecimens(meshes, progress, /*checkTopology=*/false));
    return TaskRunner::Apply([this, &document, result, title] {
      if (!result->specimens.empty()) document.addSpecimens(std::move(result->specimens), title);
      if (!result->failures.empty()) context_.reportError(tr("Could not open"), joinSentences(result->failures));
    });
  });
}

void ProjectSession::newProject() {
  if (!maybeKeepChanges()) return;
  autosave_.discard();
  context_.document.reset(Project{}, {});
}

bool ProjectSession::saveTo(const QString& file) {
  try {
    context_.document.save(file.toStdString());
  } catch (const ms::Error& e) {
    context_.reportError(tr("Save"), QString::fromStdString(e.what()));
    return false;
  }
  rememberRecent(QFileInfo(file).absoluteFilePath());
  lastFolder_ = QFileInfo(file).absolutePath();
  context_.showStatus(tr("Saved %1 and its changed landmark files.").arg(file));
  return true;
}

bool ProjectSession::save() {
  const std::filesystem::path& file = context_.document.file();
  if (file.empty()) return saveAs();
  return saveTo(QString::fromStdString(file.string()));
}

bool ProjectSession::saveAs() {
  const std::filesystem::path& current = context_.document.file();
  const QString suggested =
      current.empty() ? lastFolder_ + QStringLiteral("/project.json") : QString::fromStdString(current.string());
  QString file = QFileDialog::getSaveFileName(context_.dialogParent, tr("Save Project As"), suggested,
                                              tr("MorphoSphere projects (*.json)"));
  if (file.isEmpty()) return false;
  if (!file.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) file += QStringLiteral(".json");
  return saveTo(file);
}

bool ProjectSession::maybeKeepChanges() {
  ProjectDocument& document = context_.document;
  if (!document.isModified() || batch_) return true;
  const auto answer = QMessageBox::question(
      context_.dialogParent, tr("Unsaved changes"), tr("%1 has unsaved changes. Save them first?").arg(document.displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  autosave_.discard();
  return true;
}

void ProjectSession::setRecentMenu(QMenu* menu) {
  recentMenu_ = menu;
  rebuildRecentMenu();
}

void ProjectSession::rememberRecent(const QString& file) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentProjects")).toStringList();
  recent.removeAll(file);
  recent.prepend(file);
  while (recent.size() > 8) recent.removeLast();
  settings.setValue(QStringLiteral("recentProjects"), recent);
  rebuildRecentMenu();
}

void ProjectSession::rebuildRecentMenu() {
  if (recentMenu_ == nullptr) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentProjects")).toStringList();
  for (const QString& file : recent) {
    QAction* action = recentMenu_->addAction(QFileInfo(file).fileName() + QStringLiteral("  —  ") + QFileInfo(file).absolutePath());
    connect(action, &QAction::triggered, this, [this, file] { openFiles({file}); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void ProjectSession::offerRecovery() {
  for (const Recovery& recovery : pendingRecoveries()) {
    const QString name = recovery.project.file.empty() ? tr("an untitled project")
                                                       : QString::fromStdString(recovery.project.file.string());
    const auto answer = QMessageBox::question(
        context_.dialogParent, tr("Recover unsaved work"),
        tr("MorphoSphere was not closed properly while %1 had unsaved changes (last kept %2: %3 specimens, %4 "
           "landmarks placed or proposed).\n\nRecover them?")
            .arg(name, recovery.savedAt)
            .arg(recovery.specimens.size())
            .arg(recovery.placedPoints),
        QMessageBox::Yes | QMessageBox::No | QMessageBox::Discard, QMessageBox::Yes);
    if (answer == QMessageBox::Discard) QFile::remove(recovery.recoveryFile);
    if (answer == QMessageBox::Yes) {
      recover(recovery);
      return;
    }
  }
}

void ProjectSession::recover(const Recovery& recovery) {
  std::vector<SpecimenEntry> entries;
  for (const RecoveredSpecimen& s : recovery.specimens) entries.push_back(s.entry);
  context_.tasks.submit(tr("Recovering unsaved work"), [this, entries, recovery](const ms::Progress& progress) {
    auto result = std::make_shared<SpecimenLoadResult>(loadSpecimenMeshes(entries, progress));
    return TaskRunner::Apply([this, result, recovery] {
      QStringList problems;
      for (size_t i = 0; i < result->specimens.size() && i < recovery.specimens.size(); ++i) {
        Specimen& s = result->specimens[i];
        s.landmarksModified = recovery.specimens[i].landmarksModified;
        s.landmarks = recovery.specimens[i].points;
        for (AnnotatedPoint& p : s.landmarks) {
          if (!p.present()) continue;
          if (!s.mesh || !isValidSurfacePoint(*s.mesh, p.surface, 1e-9)) {
            problems << tr("%1: a landmark no longer fits its mesh (changed on disk?); left missing.").arg(QString::fromStdString(s.id));
            p = AnnotatedPoint{};
            continue;
          }
          p.position = evaluateSurfacePoint(*s.mesh, p.surface);
        }
      }
      Project project = recovery.project;
      context_.document.reset(std::move(project), std::move(result->specimens), /*modified=*/true);
      QFile::remove(recovery.recoveryFile);
      autosave_.flush();
      context_.showStatus(tr("Recovered the unsaved work; save it to keep it."));
      if (!result->failures.empty() || !problems.isEmpty())
        context_.reportError(tr("Recovery"),
                             joinSentences(result->failures) + QStringLiteral("\n\n") + problems.join(QLatin1Char('\n')));
    });
  });
}

NewProjectAction::NewProjectAction(QAction* action, AppContext& context, ProjectSession& session)
    : ContextAction(action, context), session_(session) {}

void NewProjectAction::onTriggered() { session_.newProject(); }

SaveAction::SaveAction(QAction* action, AppContext& context, ProjectSession& session, bool askName)
    : ContextAction(action, context), session_(session), askName_(askName) {}

void SaveAction::onTriggered() {
  if (askName_) session_.saveAs();
  else session_.save();
}

}  // namespace ms::gui
