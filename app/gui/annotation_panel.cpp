#include "app/gui/annotation_panel.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>

#include "app/gui/project_document.h"

namespace ms::gui {

AnnotationPanel::AnnotationPanel(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context), model_(context.document, context.selection) {
  cue_ = new QLabel;
  cue_->setWordWrap(true);
  cue_->setTextFormat(Qt::RichText);
  cue_->setMargin(4);
  // Wrapped to whatever width the panel has: a long cue must not widen the dock.
  cue_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  cue_->setMinimumWidth(120);
  cue_->setStyleSheet(QStringLiteral("QLabel { background: #eef3fc; border: 1px solid #b8c8ea; border-radius: 3px; }"));
  table_ = new QTableView;
  table_->setModel(&model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setWordWrap(false);
  table_->setShowGrid(false);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(LandmarkListModel::NameColumn, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(LandmarkListModel::StateColumn, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);  // the description: its full text is the tooltip
  table_->horizontalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(cue_);
  layout->addWidget(table_);

  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { context_.selection.setLandmark(current.isValid() ? current.row() : -1); });
  connect(&context_.selection, &AnnotationSelection::landmarkChanged, this, [this](int index) {
    if (index < 0) table_->selectionModel()->clear();
    else if (table_->currentIndex().row() != index)
      table_->selectionModel()->setCurrentIndex(model_.index(index, 0),
                                                QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    updateCue();
  });
  connect(&model_, &QAbstractItemModel::dataChanged, this, &AnnotationPanel::updateCue);
  connect(&model_, &QAbstractItemModel::modelReset, this, &AnnotationPanel::updateCue);
  updateCue();
}

QString AnnotationPanel::cueText() const { return cue_->text(); }

void AnnotationPanel::updateCue() {
  const int specimen = context_.selection.specimen();
  if (specimen < 0 || specimen >= context_.document.specimens().count()) {
    cue_->setText(tr("Open a project (Ctrl+O) or add meshes to place landmarks."));
    return;
  }
  const LandmarkTemplate& t = context_.document.landmarkTemplate();
  if (t.size() == 0) {
    cue_->setText(tr("The template has no landmarks yet: add them under <b>Landmark Template</b>."));
    return;
  }
  const QString id = QString::fromStdString(context_.document.specimens().specimen(specimen).id).toHtmlEscaped();
  const int placed = placedCount(context_.document.points(specimen));
  const int current = context_.selection.landmark();
  const SpecimenPoints& points = context_.document.points(specimen);
  const auto describe = [&](int i) {
    const QString description = QString::fromStdString(t.description(i)).toHtmlEscaped();
    return QStringLiteral("<b>%1. %2</b>%3")
        .arg(i + 1)
        .arg(QString::fromStdString(t.names[static_cast<size_t>(i)]).toHtmlEscaped())
        .arg(description.isEmpty() ? QString() : QStringLiteral(" — ") + description);
  };
  QString text;
  const int next = model_.nextToPlace();
  if (current >= 0 && current < static_cast<int>(points.size()) && points[static_cast<size_t>(current)].present()) {
    text = points[static_cast<size_t>(current)].state == PointState::Proposed
               ? tr("Proposed: %1<br>Enter accepts it; drag it to correct it; a click on the surface puts it there.")
                     .arg(describe(current))
               : tr("Selected: %1<br>Drag it along the surface to move it; Delete removes it.")
                     .arg(describe(current));
  } else if (next >= 0) {
    text = tr("Next to place on %1: %2<br>Click the surface.").arg(id, describe(next));
  } else {
    text = tr("All %1 landmarks of %2 are placed. Page Down goes to the next specimen.").arg(t.size()).arg(id);
  }
  cue_->setText(text + QStringLiteral("<br><span style='color:#555'>%1</span>")
                           .arg(tr("%1 of %2 placed or proposed").arg(placed).arg(t.size())));
}

}  // namespace ms::gui
