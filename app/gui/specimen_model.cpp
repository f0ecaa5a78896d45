#include "app/gui/specimen_model.h"

#include <QBrush>
#include <QColor>
#include <QLocale>
#include <QString>
#include <QStringList>
#include <utility>

namespace ms::gui {
namespace {

QString toolTipFor(const Specimen& s) {
  QStringList lines;
  lines << QString::fromStdString(s.meshPath.string());
  if (!s.loadError.empty()) lines << QString::fromStdString(s.loadError);
  if (s.report) {
    for (const std::string& problem : s.report->problems) lines << QStringLiteral("• ") + QString::fromStdString(problem);
  }
  return lines.join('\n');
}

}  // namespace

std::string checkSummary(const Specimen& s) {
  if (!s.mesh) return "unreadable";
  if (!s.report) return "not checked yet";
  const TopologyReport& r = *s.report;
  if (r.validGenus0) return s.loadError.empty() ? "valid, genus 0" : "valid, landmarks unreadable";
  if (r.components > 1) return std::to_string(r.components) + " components";
  if (r.boundaryEdges > 0) return std::to_string(r.boundaryLoops) + " holes";
  if (r.nonManifoldEdges > 0 || r.nonManifoldVertices > 0) return "non-manifold";
  if (r.genus && *r.genus != 0) return "genus " + std::to_string(*r.genus);
  return std::to_string(r.problems.size()) + (r.problems.size() == 1 ? " problem" : " problems");
}

bool needsPreparation(const Specimen& s) { return s.mesh && s.report && !s.report->validGenus0; }

viz::ScalarColoring coloringFor(const ScalarField& field) {
  viz::ScalarColoring coloring;
  coloring.name = field.name;
  coloring.values = field.values;
  bool negative = false;
  bool positive = false;
  for (double v : field.values) {
    negative = negative || v < 0.0;
    positive = positive || v > 0.0;
  }
  const bool signedField = negative && positive;
  coloring.map = signedField ? viz::ColorMap::CoolWarm : viz::ColorMap::Viridis;
  coloring.symmetricAroundZero = signedField;
  return coloring;
}

int SpecimenModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(specimens_.size());
}

int SpecimenModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant SpecimenModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= count()) return {};
  const Specimen& s = specimen(index.row());
  const QLocale locale;
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case IdColumn: return QString::fromStdString(s.id);
      case GroupColumn: return QString::fromStdString(s.group);
      case LandmarksColumn:
        // Placed of the template; proposals only colour it (the narrow column keeps the check in view).
        return s.landmarks.empty() ? QString()
                                   : QStringLiteral("%1/%2").arg(countInState(s.landmarks, PointState::Placed)).arg(s.landmarks.size());
      case VerticesColumn: return s.mesh ? locale.toString(s.mesh->vertexCount()) : QString();
      case TrianglesColumn: return s.mesh ? locale.toString(s.mesh->triangleCount()) : QString();
      case CheckColumn: return QString::fromStdString(checkSummary(s));
      default: return {};
    }
  }
  if (role == Qt::EditRole && (index.column() == IdColumn || index.column() == GroupColumn))
    return QString::fromStdString(index.column() == IdColumn ? s.id : s.group);
  if (role == Qt::ToolTipRole && index.column() == LandmarksColumn)
    return tr("Landmarks placed: %1").arg(QString::fromStdString(landmarkCountText(s.landmarks)));
  if (role == Qt::ToolTipRole) return toolTipFor(s);
  if (role == Qt::ForegroundRole && index.column() == LandmarksColumn && countInState(s.landmarks, PointState::Proposed) > 0)
    return QBrush(QColor(0x1f, 0x5f, 0xbf));  // proposals waiting to be accepted (drawn blue in the view)
  if (role == Qt::TextAlignmentRole && (index.column() == VerticesColumn || index.column() == TrianglesColumn ||
                                        index.column() == LandmarksColumn)) {
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  }
  if (role == Qt::ForegroundRole && index.column() == CheckColumn) {
    const bool good = s.report && s.report->validGenus0 && s.loadError.empty();
    return QBrush(good ? QColor(0x1b, 0x7a, 0x3a) : QColor(0xb0, 0x22, 0x1c));
  }
  return {};
}

QVariant SpecimenModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case IdColumn: return tr("Specimen");
    case GroupColumn: return tr("Group");
    case LandmarksColumn: return tr("Landmarks");
    case VerticesColumn: return tr("Vertices");
    case TrianglesColumn: return tr("Triangles");
    case CheckColumn: return tr("Check");
    default: return {};
  }
}

Qt::ItemFlags SpecimenModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags result = QAbstractTableModel::flags(index);
  if (index.isValid() && (index.column() == IdColumn || index.column() == GroupColumn) && editHandler_)
    result |= Qt::ItemIsEditable;
  return result;
}

bool SpecimenModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid() || !editHandler_) return false;
  if (index.column() != IdColumn && index.column() != GroupColumn) return false;
  return editHandler_(index.row(), static_cast<Column>(index.column()), value.toString().trimmed().toStdString());
}

void SpecimenModel::setLandmark(int row, int landmark, const AnnotatedPoint& point) {
  Specimen& s = specimens_.at(static_cast<std::size_t>(row));
  s.landmarks.at(static_cast<std::size_t>(landmark)) = point;
  s.landmarksModified = true;
  emit dataChanged(index(row, LandmarksColumn), index(row, LandmarksColumn));
}

void SpecimenModel::setLandmarks(int row, SpecimenPoints points) {
  Specimen& s = specimens_.at(static_cast<std::size_t>(row));
  s.landmarks = std::move(points);
  s.landmarksModified = true;
  emit dataChanged(index(row, LandmarksColumn), index(row, LandmarksColumn));
}

void SpecimenModel::setText(int row, Column column, const std::string& text) {
  Specimen& s = specimens_.at(static_cast<std::size_t>(row));
  (column == IdColumn ? s.id : s.group) = text;
  emit dataChanged(index(row, column), index(row, column));
}

void SpecimenModel::setLandmarkFile(int row, const std::filesystem::path& path, bool modified) {
  Specimen& s = specimens_.at(static_cast<std::size_t>(row));
  s.landmarkPath = path;
  s.landmarksModified = modified;
}

void SpecimenModel::setReport(int row, TopologyReport report) {
  specimens_.at(static_cast<std::size_t>(row)).report = std::move(report);
  emit dataChanged(index(row, CheckColumn), index(row, CheckColumn));
}

void SpecimenModel::insert(int row, std::vector<Specimen> specimens) {
  if (specimens.empty()) return;
  beginInsertRows({}, row, row + static_cast<int>(specimens.size()) - 1);
  specimens_.insert(specimens_.begin() + row, std::make_move_iterator(specimens.begin()),
                    std::make_move_iterator(specimens.end()));
  endInsertRows();
}

Specimen SpecimenModel::replace(int row, Specimen specimen) {
  std::swap(specimens_.at(static_cast<std::size_t>(row)), specimen);
  emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
  return specimen;
}

std::vector<Specimen> SpecimenModel::take(int row, int n) {
  if (n <= 0) return {};
  beginRemoveRows({}, row, row + n - 1);
  std::vector<Specimen> taken(std::make_move_iterator(specimens_.begin() + row),
                              std::make_move_iterator(specimens_.begin() + row + n));
  specimens_.erase(specimens_.begin() + row, specimens_.begin() + row + n);
  endRemoveRows();
  return taken;
}

}  // namespace ms::gui
