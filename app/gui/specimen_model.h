#pragma once
// The specimen list as a Qt table model: id, group, vertices, triangles, check status.
#include <QAbstractTableModel>
#include <vector>

#include "app/gui/specimen.h"

namespace ms::gui {

class SpecimenModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { IdColumn, GroupColumn, VerticesColumn, TrianglesColumn, CheckColumn, ColumnCount };

  using QAbstractTableModel::QAbstractTableModel;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  const Specimen& specimen(int row) const { return specimens_.at(static_cast<std::size_t>(row)); }
  int count() const { return static_cast<int>(specimens_.size()); }
  // For the undo commands: insert at `row` (0..count) and take out again.
  void insert(int row, std::vector<Specimen> specimens);
  std::vector<Specimen> take(int row, int count);
  // Puts `specimen` at `row` in place of the one there, which is returned.
  Specimen replace(int row, Specimen specimen);

private:
  std::vector<Specimen> specimens_;
};

}  // namespace ms::gui
