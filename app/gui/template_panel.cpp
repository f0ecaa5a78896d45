#include "app/gui/template_panel.h"

#include <algorithm>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "app/gui/annotation_selection.h"
#include "app/gui/project_document.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_template_io.h"

namespace ms::gui {

TemplateModel::TemplateModel(ProjectDocument& document, QObject* parent) : QAbstractTableModel(parent), document_(document) {
  connect(&document_, &ProjectDocument::templateChanged, this, [this] {
    beginResetModel();
    endResetModel();
  });
}

int TemplateModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : document_.landmarkTemplate().size(); }
int TemplateModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant TemplateModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const LandmarkTemplate& t = document_.landmarkTemplate();
  const int row = index.row();
  if (index.column() == MidplaneColumn) {
    if (role == Qt::CheckStateRole) return t.isMidplane(row) ? Qt::Checked : Qt::Unchecked;
    return {};
  }
  if (role == Qt::DisplayRole || role == Qt::EditRole)
    return QString::fromStdString(index.column() == NameColumn ? t.names[static_cast<size_t>(row)] : t.description(row));
  return {};
}

QVariant TemplateModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case NameColumn: return tr("Name");
    case DescriptionColumn: return tr("Description");
    case MidplaneColumn: return tr("Midplane");
    default: return {};
  }
}

Qt::ItemFlags TemplateModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags result = QAbstractTableModel::flags(index);
  if (!index.isValid()) return result;
  return index.column() == MidplaneColumn ? result | Qt::ItemIsUserCheckable : result | Qt::ItemIsEditable;
}

bool TemplateModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid()) return false;
  LandmarkTemplate t = document_.landmarkTemplate();
  const int row = index.row();
  std::vector<SpecimenPoints> points;
  for (int i = 0; i < document_.specimens().count(); ++i) points.push_back(document_.points(i));
  QString text;
  if (index.column() == MidplaneColumn && role == Qt::CheckStateRole) {
    t.midplane[static_cast<size_t>(row)] = value.toInt() == Qt::Checked;
    text = tr("Midplane flag of %1").arg(QString::fromStdString(t.names[static_cast<size_t>(row)]));
  } else if (index.column() == NameColumn && role == Qt::EditRole) {
    const std::string name = value.toString().trimmed().toStdString();
    if (name.empty() || name == t.names[static_cast<size_t>(row)] || t.indexOf(name) >= 0) return false;  // names stay unique
    text = tr("Rename %1 to %2").arg(QString::fromStdString(t.names[static_cast<size_t>(row)]), QString::fromStdString(name));
    t.rename(row, name);
  } else if (index.column() == DescriptionColumn && role == Qt::EditRole) {
    // One line: descriptions must survive a template CSV.
    t.descriptions[static_cast<size_t>(row)] = value.toString().simplified().toStdString();
    text = tr("Describe %1").arg(QString::fromStdString(t.names[static_cast<size_t>(row)]));
  } else {
    return false;
  }
  document_.editTemplate(t, points, text);
  return true;
}

std::vector<SpecimenPoints> pointsAfterInsert(const ProjectDocument& document, int index) {
  std::vector<SpecimenPoints> result;
  for (int i = 0; i < document.specimens().count(); ++i) {
    SpecimenPoints p = document.points(i);
    p.insert(p.begin() + std::clamp(index, 0, static_cast<int>(p.size())), AnnotatedPoint{});
    result.push_back(std::move(p));
  }
  return result;
}

std::vector<SpecimenPoints> pointsAfterErase(const ProjectDocument& document, int index) {
  std::vector<SpecimenPoints> result;
  for (int i = 0; i < document.specimens().count(); ++i) {
    SpecimenPoints p = document.points(i);
    if (index >= 0 && index < static_cast<int>(p.size())) p.erase(p.begin() + index);
    result.push_back(std::move(p));
  }
  return result;
}

std::vector<SpecimenPoints> pointsAfterMove(const ProjectDocument& document, int from, int to) {
  std::vector<SpecimenPoints> result;
  for (int i = 0; i < document.specimens().count(); ++i) {
    SpecimenPoints p = document.points(i);
    if (from >= 0 && from < static_cast<int>(p.size()) && to >= 0 && to < static_cast<int>(p.size())) {
      const AnnotatedPoint moved = p[static_cast<size_t>(from)];
      p.erase(p.begin() + from);
      p.insert(p.begin() + to, moved);
    }
    result.push_back(std::move(p));
  }
  return result;
}

QStringList specimensWithPoint(const ProjectDocument& document, int index) {
  QStringList ids;
  for (int i = 0; i < document.specimens().count(); ++i) {
    const SpecimenPoints& p = document.points(i);
    if (index < static_cast<int>(p.size()) && p[static_cast<size_t>(index)].present())
      ids << QString::fromStdString(document.specimens().specimen(i).id);
  }
  return ids;
}

TemplatePanel::TemplatePanel(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context), model_(context.document) {
  table_ = new QTableView;
  table_->setModel(&model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(TemplateModel::DescriptionColumn, QHeaderView::Interactive);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->horizontalHeader()->setSectionResizeMode(TemplateModel::NameColumn, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(TemplateModel::MidplaneColumn, QHeaderView::ResizeToContents);
  table_->setWordWrap(false);
  // Two short rows, so that the panel stays narrow beside the 3D view.
  auto* editButtons = new QHBoxLayout;
  auto* fileButtons = new QHBoxLayout;
  QHBoxLayout* buttons = editButtons;
  const auto button = [&](const QString& label, const QString& tip, auto slot) {
    auto* b = new QPushButton(label);
    b->setToolTip(tip);
    connect(b, &QPushButton::clicked, this, slot);
    buttons->addWidget(b);
  };
  button(tr("Add"), tr("Add a landmark after the selected one"), [this] { addLandmark(); });
  button(tr("Remove"), tr("Remove the selected landmark from the template (and from every specimen)"),
         [this] { removeLandmark(currentRow()); });
  button(tr("Up"), tr("Move the selected landmark up"), [this] { moveLandmark(currentRow(), currentRow() - 1); });
  button(tr("Down"), tr("Move the selected landmark down"), [this] { moveLandmark(currentRow(), currentRow() + 1); });
  buttons = fileButtons;
  button(tr("Import…"), tr("Replace the template by one from a file (.json or .csv); landmarks are matched by name"), [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Import Landmark Template"), context_.lastFolder(),
                                                      tr("Landmark templates (*.json *.csv)"));
    if (!file.isEmpty()) importTemplate(file);
  });
  button(tr("Export…"), tr("Save the template for other projects (.json keeps the directions, .csv is a table)"), [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export Landmark Template"), context_.lastFolder(),
                                                      tr("Landmark template (*.json);;Landmark template table (*.csv)"));
    if (!file.isEmpty()) exportTemplate(file);
  });
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(table_);
  layout->addLayout(editButtons);
  layout->addLayout(fileButtons);
}

int TemplatePanel::currentRow() const {
  const QModelIndex index = table_->currentIndex();
  return index.isValid() ? index.row() : -1;
}

void TemplatePanel::addLandmark() {
  ProjectDocument& document = context_.document;
  LandmarkTemplate t = document.landmarkTemplate();
  const int at = currentRow() < 0 ? t.size() : currentRow() + 1;
  std::string name;
  for (int k = t.size() + 1; name.empty() || t.indexOf(name) >= 0; ++k) name = "landmark_" + std::to_string(k);
  t.insert(at, name);
  document.editTemplate(t, pointsAfterInsert(document, at), tr("Add landmark %1").arg(QString::fromStdString(name)));
  table_->setCurrentIndex(model_.index(at, TemplateModel::NameColumn));
  table_->edit(table_->currentIndex());
}

void TemplatePanel::removeLandmark(int index, bool confirm) {
  ProjectDocument& document = context_.document;
  if (index < 0 || index >= document.landmarkTemplate().size()) return;
  const QString name = QString::fromStdString(document.landmarkTemplate().names[static_cast<size_t>(index)]);
  const QStringList losing = specimensWithPoint(document, index);
  if (confirm && !losing.isEmpty()) {
    const auto answer = QMessageBox::question(
        this, tr("Remove %1").arg(name),
        tr("%n specimen(s) lose their point %1: %2.\n\nRemove it from the template? (Edit ▸ Undo brings it back.)", "",
           losing.size())
            .arg(name, losing.join(QStringLiteral(", "))));
    if (answer != QMessageBox::Yes) return;
  }
  LandmarkTemplate t = document.landmarkTemplate();
  t.erase(index);
  document.editTemplate(t, pointsAfterErase(document, index),
                        losing.isEmpty() ? tr("Remove landmark %1").arg(name)
                                         : tr("Remove landmark %1 (from %2)").arg(name, losing.join(QStringLiteral(", "))));
  if (context_.selection.landmark() >= t.size()) context_.selection.setLandmark(t.size() - 1);
}

void TemplatePanel::moveLandmark(int from, int to) {
  ProjectDocument& document = context_.document;
  LandmarkTemplate t = document.landmarkTemplate();
  if (from < 0 || to < 0 || from >= t.size() || to >= t.size()) return;
  const QString name = QString::fromStdString(t.names[static_cast<size_t>(from)]);
  t.move(from, to);
  document.editTemplate(t, pointsAfterMove(document, from, to), tr("Move %1 in the template").arg(name));
  table_->setCurrentIndex(model_.index(to, TemplateModel::NameColumn));
}

void TemplatePanel::importTemplate(const QString& file) {
  ProjectDocument& document = context_.document;
  try {
    const LandmarkTemplate imported = readLandmarkTemplateFile(file.toStdString());
    const LandmarkTemplate& old = document.landmarkTemplate();
    // Points follow their landmark by name; names the new template lacks are dropped (and named).
    std::vector<SpecimenPoints> points;
    for (int i = 0; i < document.specimens().count(); ++i) {
      SpecimenPoints p(static_cast<size_t>(imported.size()));
      for (int k = 0; k < imported.size(); ++k) {
        const int before = old.indexOf(imported.names[static_cast<size_t>(k)]);
        if (before >= 0 && before < static_cast<int>(document.points(i).size()))
          p[static_cast<size_t>(k)] = document.points(i)[static_cast<size_t>(before)];
      }
      points.push_back(std::move(p));
    }
    QStringList dropped;
    for (int k = 0; k < old.size(); ++k)
      if (imported.indexOf(old.names[static_cast<size_t>(k)]) < 0 && !specimensWithPoint(document, k).isEmpty())
        dropped << QString::fromStdString(old.names[static_cast<size_t>(k)]);
    if (!dropped.isEmpty() &&
        QMessageBox::question(this, tr("Import Landmark Template"),
                              tr("The imported template has no %1; the points placed for it are dropped. Import?")
                                  .arg(dropped.join(QStringLiteral(", ")))) != QMessageBox::Yes)
      return;
    document.editTemplate(imported, points, tr("Import template %1").arg(QFileInfo(file).fileName()));
  } catch (const ms::Error& e) {
    context_.reportError(tr("Import Landmark Template"), QString::fromStdString(e.what()));
  }
}

void TemplatePanel::exportTemplate(const QString& file) {
  try {
    writeLandmarkTemplateFile(file.toStdString(), context_.document.landmarkTemplate());
    context_.showStatus(tr("Template written: %1").arg(file));
  } catch (const ms::Error& e) {
    context_.reportError(tr("Export Landmark Template"), QString::fromStdString(e.what()));
  }
}

}  // namespace ms::gui
