#include "app/gui/prepare_reaction.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QUndoStack>
#include <algorithm>
#include <filesystem>
#include <system_error>

#include "app/gui/annotation_selection.h"
#include "app/gui/project_document.h"
#include "app/gui/specimen_view.h"
#include "app/gui/task_runner.h"
#include "app/gui/specimen_commands.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/mesh/triangle_bvh.h"
#include "core/prepare/prepare_surface.h"

namespace ms::gui {
namespace {

const ScalarField* distanceField(const Specimen& s) {
  for (const ScalarField& field : s.scalars) {
    if (field.name == kDistanceToOriginal) return &field;
  }
  return nullptr;
}

QString preparationHtml(const QString& id, const PreparationResult& r) {
  const SurfaceDeviation& d = r.deviation;
  auto row = [](const QString& label, const QString& value) {
    return QStringLiteral("<tr><td>%1</td><td align=\"right\">%2</td></tr>").arg(label, value);
  };
  auto deviation = [&row](const QString& label, double absolute, double relative) {
    return row(label, QStringLiteral("%1 (%2 % of the diagonal)").arg(absolute, 0, 'g', 4).arg(relative * 100.0, 0, 'f', 3));
  };
  QString html = QObject::tr("<h3>Prepared %1</h3><table cellspacing=\"4\">").arg(id.toHtmlEscaped());
  html += row(QObject::tr("Vertices before"), QString::number(r.verticesBefore));
  html += row(QObject::tr("Vertices after"), QString::number(r.verticesAfter));
  html += deviation(QObject::tr("Deviation, mean"), d.twoSided.mean, d.meanRelative());
  html += deviation(QObject::tr("Deviation, 95th percentile"), d.twoSided.percentile95, d.percentile95Relative());
  html += deviation(QObject::tr("Deviation, max"), d.twoSided.max, d.maxRelative());
  html += row(QObject::tr("Bounding-box diagonal"), QString::number(d.referenceDiagonal, 'g', 6));
  html += QStringLiteral("</table><pre>%1</pre>").arg(QString::fromStdString(describePreparation(r)).toHtmlEscaped());
  html += QObject::tr("<p>Specimen &gt; Keep Prepared Surface replaces the specimen's surface (undoable).</p>");
  return html;
}

}  // namespace

void PreparationSession::set(std::unique_ptr<Pending> pending) {
  pending_ = std::move(pending);
  emit changed();
}

void PreparationSession::clear() {
  if (!pending_) return;
  pending_.reset();
  emit changed();
}

PrepareReaction::PrepareReaction(QAction* action, AppContext& context, PreparationSession& session)
    : ContextAction(action, context), session_(session) {
  action->setEnabled(false);
  connect(&context.specimenView, &SpecimenView::shown, this, [this](int) {
    session_.clear();  // the preview is gone with the selection
    updateEnabled();
  });
  connect(&context.specimenView, &SpecimenView::reportShown, this, [this](int) { updateEnabled(); });
}

void PrepareReaction::updateEnabled() {
  const int row = context().selection.specimen();
  action()->setEnabled(row >= 0 && row < context().document.specimens().count() && needsPreparation(context().document.specimens().specimen(row)));
}

void PrepareReaction::onTriggered() {
  const int row = context().selection.specimen();
  if (row < 0 || row >= context().document.specimens().count()) return;
  const Specimen& s = context().document.specimens().specimen(row);
  if (!needsPreparation(s)) return;
  const std::shared_ptr<const TriangleMesh> source = s.mesh;
  const QString id = QString::fromStdString(s.id);
  context().tasks.submit(tr("Preparing %1").arg(id), [this, source, row, id](const ms::Progress& progress) {
    auto result = std::make_shared<PreparationResult>(prepareSurface(*source, {}, progress.sub(0.0, 0.9)));
    // Per vertex of the prepared surface: distance to the closest point of the original one.
    std::vector<double> distances(static_cast<std::size_t>(result->mesh.vertexCount()));
    const TriangleBvh original(*source);
    for (std::size_t i = 0; i < distances.size(); ++i) {
      if (i % 4096 == 0) progress.step(0.9 + 0.1 * static_cast<double>(i) / static_cast<double>(distances.size()),
                                       "Measuring the distance to the original surface");
      distances[i] = original.closest(result->mesh.vertices[i]).distance();
    }
    return TaskRunner::Apply([this, result, source, row, id, distances = std::move(distances)]() mutable {
      // The specimen may have been removed or replaced meanwhile: then the result is stale.
      if (row >= context().document.specimens().count() || context().document.specimens().specimen(row).mesh != source ||
          context().selection.specimen() != row) {
        context().showStatus(tr("Preparation of %1 discarded: the selection changed meanwhile.").arg(id));
        return;
      }
      auto pending = std::make_unique<PreparationSession::Pending>();
      pending->row = row;
      pending->source = source;
      pending->prepared = context().document.specimens().specimen(row);
      pending->prepared.mesh = std::make_shared<const TriangleMesh>(std::move(result->mesh));
      pending->prepared.report = result->resultReport;
      pending->prepared.scalars = {ScalarField{kDistanceToOriginal, std::move(distances)}};
      ScalarField field = pending->prepared.scalars.front();
      const QString html = preparationHtml(id, *result);
      const TriangleMesh& mesh = *pending->prepared.mesh;
      session_.set(std::move(pending));
      context().specimenView.showPreview(html, mesh, coloringFor(field));
    });
  });
}

KeepPreparedReaction::KeepPreparedReaction(QAction* action, AppContext& context, PreparationSession& session)
    : ContextAction(action, context), session_(session) {
  action->setEnabled(false);
  connect(&session_, &PreparationSession::changed, this, [this] { this->action()->setEnabled(session_.pending() != nullptr); });
}

void KeepPreparedReaction::onTriggered() {
  const PreparationSession::Pending* pending = session_.pending();
  if (pending == nullptr) return;
  SpecimenModel& model = context().document.specimens();
  if (pending->row >= model.count() || model.specimen(pending->row).mesh != pending->source) {
    session_.clear();
    return;
  }
  const QString text = tr("Prepare %1").arg(QString::fromStdString(pending->prepared.id));
  const int row = pending->row;
  Specimen prepared = pending->prepared;
  // Landmarks are points of the old triangles: put each onto the prepared surface (closest point).
  if (placedCount(prepared.landmarks) > 0) {
    const TriangleBvh tree(*prepared.mesh);
    for (AnnotatedPoint& p : prepared.landmarks) {
      if (!p.present()) continue;
      const TriangleHit hit = tree.closest(p.position);
      p.surface = {hit.triangle, hit.barycentric};
      p.position = hit.point;
    }
    prepared.landmarksModified = true;
  }
  session_.clear();
  context().document.undoStack().push(new ReplaceSpecimenCommand(model, row, std::move(prepared), text));
  context().specimenView.setColorBy(kDistanceToOriginal);
}

SavePreparedReaction::SavePreparedReaction(QAction* action, AppContext& context, PreparationSession& session)
    : ContextAction(action, context), session_(session) {
  action->setEnabled(false);
  connect(&session_, &PreparationSession::changed, this, [this] { updateEnabled(); });
  connect(&context.specimenView, &SpecimenView::shown, this, [this](int) { updateEnabled(); });
}

const Specimen* SavePreparedReaction::target() const {
  if (session_.pending() != nullptr) return &session_.pending()->prepared;
  const int row = context().selection.specimen();
  if (row < 0 || row >= context().document.specimens().count()) return nullptr;
  const Specimen& s = context().document.specimens().specimen(row);
  return s.mesh && distanceField(s) != nullptr ? &s : nullptr;
}

void SavePreparedReaction::updateEnabled() { action()->setEnabled(target() != nullptr); }

void SavePreparedReaction::onTriggered() {
  const Specimen* s = target();
  if (s == nullptr) return;
  const std::shared_ptr<const TriangleMesh> mesh = s->mesh;
  const ScalarField field = *distanceField(*s);
  const std::filesystem::path original = s->meshPath;
  const QString suggested = QFileInfo(QString::fromStdString(original.string())).absolutePath() + QStringLiteral("/") +
                            QString::fromStdString(s->id) + QStringLiteral("_prepared.ply");
  QString file = QFileDialog::getSaveFileName(context().dialogParent, tr("Save Prepared Surface As"), suggested, tr("PLY meshes (*.ply)"));
  if (file.isEmpty()) return;
  if (!file.endsWith(QStringLiteral(".ply"), Qt::CaseInsensitive)) file += QStringLiteral(".ply");
  const std::filesystem::path target = file.toStdString();
  std::error_code ec;
  if (!original.empty() && std::filesystem::exists(original, ec) && std::filesystem::equivalent(target, original, ec)) {
    context().reportError(tr("Save Prepared Surface"),
                         tr("%1 is the specimen's original mesh file; choose another name.").arg(file));
    return;
  }
  try {
    VertexAttributes attributes;
    attributes.scalars.push_back(field);
    writePly(target, *mesh, attributes);
    context().showStatus(tr("Prepared surface written: %1").arg(file));
  } catch (const ms::Error& e) {
    context().reportError(tr("Save Prepared Surface"), QString::fromStdString(e.what()));
  }
}

}  // namespace ms::gui
