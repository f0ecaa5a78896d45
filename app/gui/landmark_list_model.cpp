#include "app/gui/landmark_list_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>

namespace ms::gui {

LandmarkListModel::LandmarkListModel(ProjectDocument& document, AnnotationSelection& selection, QObject* parent)
    : QAbstractTableModel(parent), document_(document), selection_(selection) {
  connect(&document_, &ProjectDocument::templateChanged, this, &LandmarkListModel::refreshAll);
  connect(&selection_, &AnnotationSelection::specimenChanged, this, &LandmarkListModel::refreshAll);
  connect(&document_, &ProjectDocument::pointsChanged, this, [this](int specimen) {
    if (specimen == selection_.specimen()) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
  });
  // The "next" cue can move with any single change: refresh the state column.
  connect(&document_, &ProjectDocument::pointChanged, this, [this](int specimen, int) {
    if (specimen == selection_.specimen()) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
  });
  connect(&selection_, &AnnotationSelection::landmarkChanged, this,
          [this] { emit dataChanged(index(0, StateColumn), index(rowCount() - 1, StateColumn)); });
}

void LandmarkListModel::refreshAll() {
  beginResetModel();
  endResetModel();
}

const SpecimenPoints* LandmarkListModel::points() const {
  const int s = selection_.specimen();
  if (s < 0 || s >= document_.specimens().count()) return nullptr;
  return &document_.points(s);
}

int LandmarkListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : document_.landmarkTemplate().size();
}

int LandmarkListModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

int LandmarkListModel::nextToPlace() const {
  const SpecimenPoints* p = points();
  if (p == nullptr) return -1;
  const int current = selection_.landmark();
  // As LandmarkInteraction decides a click: the current one unless it is placed, else the next missing one.
  if (current >= 0 && current < static_cast<int>(p->size()) && (*p)[static_cast<size_t>(current)].state != PointState::Placed)
    return current;
  return nextMissing(*p, current);
}

QString LandmarkListModel::stateText(int row) const {
  const SpecimenPoints* p = points();
  if (p == nullptr || row >= static_cast<int>(p->size())) return {};
  switch ((*p)[static_cast<size_t>(row)].state) {
    case PointState::Placed: return tr("placed");
    case PointState::Proposed: return tr("proposed");
    case PointState::Missing: return row == nextToPlace() ? tr("▶ next") : tr("missing");
  }
  return {};
}

QVariant LandmarkListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const LandmarkTemplate& t = document_.landmarkTemplate();
  const int row = index.row();
  const SpecimenPoints* p = points();
  const PointState state = p != nullptr && row < static_cast<int>(p->size()) ? (*p)[static_cast<size_t>(row)].state
                                                                             : PointState::Missing;
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case NameColumn:
        return QStringLiteral("%1. %2%3")
            .arg(row + 1)
            .arg(QString::fromStdString(t.names[static_cast<size_t>(row)]))
            .arg(t.isMidplane(row) ? tr(" (midplane)") : QString());
      case StateColumn: return stateText(row);
      case DescriptionColumn: return QString::fromStdString(t.description(row));
      default: return {};
    }
  }
  if (role == Qt::ToolTipRole) return QString::fromStdString(t.description(row));
  if (role == Qt::ForegroundRole && index.column() == StateColumn) {
    if (state == PointState::Placed) return QBrush(QColor(0x1b, 0x7a, 0x3a));
    if (state == PointState::Proposed) return QBrush(QColor(0xa0, 0x60, 0x00));
    return QBrush(row == nextToPlace() ? QColor(0x1f, 0x4e, 0xb4) : QColor(0x80, 0x80, 0x80));
  }
  if (role == Qt::FontRole && row == nextToPlace()) {
    QFont font;
    font.setBold(true);
    return font;
  }
  return {};
}

QVariant LandmarkListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case NameColumn: return tr("Landmark");
    case StateColumn: return tr("State");
    case DescriptionColumn: return tr("Description");
    default: return {};
  }
}

}  // namespace ms::gui
