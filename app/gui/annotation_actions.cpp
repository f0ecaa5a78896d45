#include "app/gui/annotation_actions.h"

#include <algorithm>
#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <memory>

#include "app/gui/annotation/analysis_proposal.h"
#include "app/gui/annotation/landmark_proposal.h"
#include "app/gui/annotation_controller.h"
#include "app/gui/annotation_selection.h"
#include "app/gui/landmark_commands.h"
#include "app/gui/project_document.h"
#include "app/gui/specimen_loading.h"
#include "app/gui/task_runner.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"

namespace ms::gui {
namespace {

QString joinNames(const std::vector<std::string>& names) {
  QStringList list;
  for (const std::string& n : names) list << QString::fromStdString(n);
  return list.join(QStringLiteral(", "));
}

}  // namespace

StepSpecimenAction::StepSpecimenAction(QAction* action, AppContext& context, int step)
    : ContextAction(action, context), step_(step) {}

void StepSpecimenAction::onTriggered() {
  const int count = context().document.specimens().count();
  if (count == 0) return;
  const int row = context().selection.specimen();
  context().selectSpecimen(row < 0 ? 0 : std::clamp(row + step_, 0, count - 1));
}

StepLandmarkAction::StepLandmarkAction(QAction* action, AppContext& context, int step)
    : ContextAction(action, context), step_(step) {}

void StepLandmarkAction::onTriggered() {
  const int n = context().document.landmarkTemplate().size();
  if (n == 0) return;
  const int current = context().selection.landmark();
  context().selection.setLandmark(current < 0 ? (step_ > 0 ? 0 : n - 1) : ((current + step_) % n + n) % n);
}

DeleteLandmarkAction::DeleteLandmarkAction(QAction* action, AppContext& context, AnnotationController& controller)
    : ContextAction(action, context), controller_(controller) {}
void DeleteLandmarkAction::onTriggered() { controller_.deleteCurrent(); }

AcceptProposalAction::AcceptProposalAction(QAction* action, AppContext& context, AnnotationController& controller)
    : ContextAction(action, context), controller_(controller) {}
void AcceptProposalAction::onTriggered() { controller_.acceptCurrent(); }

ShowLabelsAction::ShowLabelsAction(QAction* action, AppContext& context, AnnotationController& controller)
    : ContextAction(action, context), controller_(controller) {
  action->setCheckable(true);
  action->setChecked(controller.labelsVisible());
}
void ShowLabelsAction::onTriggered() { controller_.setLabelsVisible(action()->isChecked()); }

void ImportLandmarksAction::onTriggered() {
  if (currentSurfaceRow() < 0) return;
  const QString file = QFileDialog::getOpenFileName(
      context().dialogParent, tr("Import Landmarks"), context().lastFolder(),
      tr("Landmark files (*.csv *.fcsv *.json *.pts *.nts *.stv);;All files (*)"));
  if (!file.isEmpty()) importFile(file);
}

void ImportLandmarksAction::importFile(const QString& file) {
  if (currentSurfaceRow() < 0) return;
  ProjectDocument& document = context().document;
  const int row = context().selection.specimen();
  const Specimen& specimen = document.specimens().specimen(row);
  const LandmarkTemplate& t = document.landmarkTemplate();
  try {
    const LandmarkList list = readLandmarks(file.toStdString());
    LandmarkList known;
    std::vector<std::string> unknown, absent;
    for (const NamedLandmark& landmark : list) {
      if (t.indexOf(landmark.name) >= 0) known.push_back(landmark);
      else unknown.push_back(landmark.name);
    }
    for (const std::string& name : t.names)
      if (std::none_of(list.begin(), list.end(), [&](const NamedLandmark& l) { return l.name == name; })) absent.push_back(name);
    std::vector<std::string> notes;
    const SpecimenPoints imported = landmarksOnSurface(*specimen.mesh, known, t, file.toStdString(), &notes);
    // Present points of the file replace the specimen's; the others keep what the specimen has.
    SpecimenPoints after = document.points(row);
    int count = 0;
    for (size_t k = 0; k < after.size() && k < imported.size(); ++k)
      if (imported[k].present()) {
        after[k] = imported[k];
        ++count;
      }
    document.undoStack().push(new SetSpecimenLandmarksCommand(
        document, row, after, tr("Import %1 landmarks onto %2").arg(count).arg(QString::fromStdString(specimen.id))));
    QStringList report;
    report << tr("%1 landmarks imported onto %2 from %3.").arg(count).arg(QString::fromStdString(specimen.id), QFileInfo(file).fileName());
    if (!unknown.empty()) report << tr("Not in the template (left out): %1.").arg(joinNames(unknown));
    if (!absent.empty()) report << tr("Template landmarks the file lacks: %1.").arg(joinNames(absent));
    for (const std::string& note : notes) report << QString::fromStdString(note);
    if (unknown.empty() && notes.empty()) context().showStatus(report.join(QLatin1Char(' ')));
    else context().reportError(tr("Import Landmarks"), report.join(QStringLiteral("\n\n")));
  } catch (const ms::Error& e) {
    context().reportError(tr("Import Landmarks"), QString::fromStdString(e.what()));
  }
}

void SaveLandmarksAsAction::onTriggered() {
  if (currentSurfaceRow() < 0) return;
  const QString id = QString::fromStdString(context().document.specimens().specimen(context().selection.specimen()).id);
  const QString file = QFileDialog::getSaveFileName(
      context().dialogParent, tr("Save Landmarks As"), context().lastFolder() + QStringLiteral("/") + id + QStringLiteral(".csv"),
      tr("CSV (*.csv);;3D Slicer markups (*.mrk.json);;3D Slicer fiducials (*.fcsv);;Morpho / IDAV (*.pts);;NTSYS (*.nts);;MorphoDig (*.stv)"));
  if (!file.isEmpty()) saveFile(file);
}

void SaveLandmarksAsAction::saveFile(const QString& file) {
  const int row = context().selection.specimen();
  if (row < 0) return;
  const ProjectDocument& document = context().document;
  const LandmarkTemplate& t = document.landmarkTemplate();
  LandmarkList list;
  for (int k = 0; k < t.size(); ++k) {
    const AnnotatedPoint& p = document.points(row)[static_cast<size_t>(k)];
    list.push_back({t.names[static_cast<size_t>(k)], p.state == PointState::Placed ? std::optional<Vec3>(p.position) : std::nullopt});
  }
  try {
    writeLandmarks(file.toStdString(), list);
    context().showStatus(tr("Landmarks written: %1").arg(file));
  } catch (const ms::Error& e) {
    context().reportError(tr("Save Landmarks As"), QString::fromStdString(e.what()));
  }
}

void ProposeLandmarksAction::onTriggered() {
  if (currentSurfaceRow() < 0) return;
  ProjectDocument& document = context().document;
  const int row = context().selection.specimen();
  // The source: the other specimen with the most placed landmarks (first in the list on ties).
  int source = -1, best = 0;
  for (int i = 0; i < document.specimens().count(); ++i) {
    if (i == row || !document.specimens().specimen(i).mesh) continue;
    int placed = 0;
    for (const AnnotatedPoint& p : document.points(i)) placed += p.state == PointState::Placed;
    if (placed > best) {
      best = placed;
      source = i;
    }
  }
  if (source < 0) {
    context().reportError(tr("Propose Landmarks"), tr("No other specimen has placed landmarks to carry over yet."));
    return;
  }
  const auto sourceMesh = document.specimens().specimen(source).mesh;
  const auto targetMesh = document.specimens().specimen(row).mesh;
  SpecimenPoints sourcePoints = document.points(source);
  for (AnnotatedPoint& p : sourcePoints)
    if (p.state != PointState::Placed) p = AnnotatedPoint{};  // carry placed points only
  const QString sourceId = QString::fromStdString(document.specimens().specimen(source).id);
  const QString targetId = QString::fromStdString(document.specimens().specimen(row).id);
  // After a run: refined through the consistent parameterization (the run's consensus pulled back
  // through this specimen's conformal map); the alignment gives the initial guesses.
  const std::shared_ptr<const ProjectAnalysis> analysis = document.analysis();
  const std::vector<std::string> names = document.landmarkTemplate().names;
  const std::string targetKey = targetId.toStdString();
  context().tasks.submit(tr("Proposing landmarks for %1 from %2").arg(targetId, sourceId),
                         [this, sourceMesh, targetMesh, sourcePoints, row, sourceId, targetId, analysis, names,
                          targetKey](const ms::Progress& progress) {
                           auto result = std::make_shared<ProposalResult>(
                               proposeByAlignment(*sourceMesh, sourcePoints, *targetMesh, {}, progress.sub(0.0, 0.5)));
                           QString how = tr("aligned to %1, surfaces %2 apart (RMS)").arg(sourceId).arg(result->rmsDistance, 0, 'g', 3);
                           const std::optional<SphereProposalInputs> sphere =
                               analysis ? sphereProposalInputs(*analysis, targetKey, *targetMesh, names, progress.sub(0.5, 0.95))
                                        : std::nullopt;
                           if (sphere) {
                             const SphereProposalResult refined =
                                 proposeThroughSphere(*targetMesh, sphere->surfaceOnSphere, sphere->consensus, result->points);
                             result->points = refined.points;
                             how = tr("through the run's parameterization (rotation fitted to the alignment to %1, %2° mean misfit)")
                                       .arg(sourceId)
                                       .arg(refined.guessResidualRad * 180.0 / 3.14159265358979323846, 0, 'f', 1);
                           } else if (analysis) {
                             how += tr("; the last run's landmarks differ from the template, so it was not used");
                           }
                           return TaskRunner::Apply([this, result, row, targetMesh, targetId, how] {
                             ProjectDocument& doc = context().document;
                             if (row >= doc.specimens().count() || doc.specimens().specimen(row).mesh != targetMesh) return;
                             SpecimenPoints after = doc.points(row);
                             int proposed = 0;
                             for (size_t k = 0; k < after.size() && k < result->points.size(); ++k)
                               if (after[k].state != PointState::Placed && result->points[k].present()) {
                                 after[k] = result->points[k];
                                 ++proposed;
                               }
                             doc.undoStack().push(new SetSpecimenLandmarksCommand(
                                 doc, row, after, tr("Propose %1 landmarks for %2").arg(proposed).arg(targetId)));
                             context().showStatus(tr("%1 landmarks proposed %2. Enter accepts, a drag corrects.")
                                                      .arg(proposed)
                                                      .arg(how));
                             const int first = nextMissing(after, -1);
                             for (size_t k = 0; k < after.size(); ++k)
                               if (after[k].state == PointState::Proposed) {
                                 context().selection.setLandmark(static_cast<int>(k));
                                 return;
                               }
                             context().selection.setLandmark(first);
                           });
                         });
}

}  // namespace ms::gui
