#pragma once
// The specimen list as a Qt table model: id, group, landmarks placed, vertices, triangles, check
// status. Id and group are editable; an edit goes to editHandler (the document makes it undoable).
#include <QAbstractTableModel>
#include <functional>
#include <vector>

#include "app/gui/specimen.h"

namespace ms::gui {

class SpecimenModel : public QAbstractTableModel {
  Q_OBJECT
public:
  // The check beside the landmarks, where a narrow panel still shows it; sizes last.
  enum Column { IdColumn, GroupColumn, LandmarksColumn, CheckColumn, VerticesColumn, TrianglesColumn, ColumnCount };
  // Asked for an id or group edit from the table (row, column, new text); true when accepted.
  using EditHandler = std::function<bool(int, Column, const std::string&)>;

  using QAbstractTableModel::QAbstractTableModel;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  void setEditHandler(EditHandler handler) { editHandler_ = std::move(handler); }

  const Specimen& specimen(int row) const { return specimens_.at(static_cast<std::size_t>(row)); }
  int count() const { return static_cast<int>(specimens_.size()); }
  // For the undo commands: insert at `row` (0..count) and take out again.
  void insert(int row, std::vector<Specimen> specimens);
  std::vector<Specimen> take(int row, int count);
  // Puts `specimen` at `row` in place of the one there, which is returned.
  Specimen replace(int row, Specimen specimen);
  // In-place edits (the document's commands call these); each marks the landmarks modified.
  void setLandmark(int row, int index, const AnnotatedPoint& point);
  void setLandmarks(int row, SpecimenPoints points);
  void setText(int row, Column column, const std::string& text);  // IdColumn or GroupColumn
  void setLandmarkFile(int row, const std::filesystem::path& path, bool modified);
  // The topology check's report, when it finishes after the specimen was added (no undo: it is
  // derived from the mesh, which does not change).
  void setReport(int row, TopologyReport report);

private:
  std::vector<Specimen> specimens_;
  EditHandler editHandler_;
};

}  // namespace ms::gui
