#pragma once
// The landmark template panel: names, order, descriptions and midplane flags, editable in place;
// add, remove (the specimens that lose a placed point are named first), reorder, import, export.
// Every change is one undo step of the document.
#include <QAbstractTableModel>
#include <QWidget>

#include <vector>

#include "app/gui/annotation/landmark_points.h"
#include "app/gui/app_context.h"

class QTableView;

namespace ms::gui {

class ProjectDocument;

class TemplateModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { NameColumn, DescriptionColumn, MidplaneColumn, ColumnCount };
  explicit TemplateModel(ProjectDocument& document, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

private:
  ProjectDocument& document_;
};

// Template edits with the specimens' points kept in step (Qt-free logic, used by the panel).
std::vector<SpecimenPoints> pointsAfterInsert(const ProjectDocument& document, int index);
std::vector<SpecimenPoints> pointsAfterErase(const ProjectDocument& document, int index);
std::vector<SpecimenPoints> pointsAfterMove(const ProjectDocument& document, int from, int to);
// "A01, B03" — the specimens with a placed or proposed point at `index`.
QStringList specimensWithPoint(const ProjectDocument& document, int index);

class TemplatePanel : public QWidget {
  Q_OBJECT
public:
  explicit TemplatePanel(AppContext& context, QWidget* parent = nullptr);

  void addLandmark();
  // Asks first when specimens would lose points (unless `confirm` is false).
  void removeLandmark(int index, bool confirm = true);
  void moveLandmark(int from, int to);
  void importTemplate(const QString& file);
  void exportTemplate(const QString& file);
  QSize sizeHint() const override { return {330, 420}; }

private:
  int currentRow() const;

  AppContext& context_;
  TemplateModel model_;
  QTableView* table_ = nullptr;
};

}  // namespace ms::gui
