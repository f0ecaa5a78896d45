#pragma once
// Every template landmark of the current specimen, placed, proposed or missing, with its description.
#include <QAbstractTableModel>

#include "app/gui/annotation_selection.h"
#include "app/gui/project_document.h"

namespace ms::gui {

class LandmarkListModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { NameColumn, StateColumn, DescriptionColumn, ColumnCount };

  LandmarkListModel(ProjectDocument& document, AnnotationSelection& selection, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  // "placed", "proposed", "missing" (with "next" for the next one to place).
  QString stateText(int row) const;
  // The landmark a click places: the current one, else the next missing one (-1: none).
  int nextToPlace() const;

private:
  void refreshAll();
  const SpecimenPoints* points() const;

  ProjectDocument& document_;
  AnnotationSelection& selection_;
};

}  // namespace ms::gui
