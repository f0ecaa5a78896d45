#pragma once
// Undoable edits of the document's landmarks, template and specimen fields.
#include <QUndoCommand>
#include <vector>

#include "app/gui/project_document.h"

namespace ms::gui {

// One landmark of one specimen from `before` to `after` (place, move, delete, accept).
class SetLandmarkCommand : public QUndoCommand {
public:
  SetLandmarkCommand(ProjectDocument& document, int specimen, int index, AnnotatedPoint before, AnnotatedPoint after,
                     const QString& text);
  void redo() override;
  void undo() override;

private:
  ProjectDocument& document_;
  int specimen_, index_;
  AnnotatedPoint before_, after_;
};

// All landmarks of one specimen at once (import, proposal).
class SetSpecimenLandmarksCommand : public QUndoCommand {
public:
  SetSpecimenLandmarksCommand(ProjectDocument& document, int specimen, SpecimenPoints after, const QString& text);
  void redo() override;
  void undo() override;

private:
  ProjectDocument& document_;
  int specimen_;
  SpecimenPoints before_, after_;
};

// The template and every specimen's landmarks (add, rename, reorder, remove, import a template).
class EditTemplateCommand : public QUndoCommand {
public:
  EditTemplateCommand(ProjectDocument& document, LandmarkTemplate after, std::vector<SpecimenPoints> pointsAfter,
                      const QString& text);
  void redo() override;
  void undo() override;

private:
  ProjectDocument& document_;
  LandmarkTemplate before_, after_;
  std::vector<SpecimenPoints> pointsBefore_, pointsAfter_;
};

// A specimen's id or group.
class SetSpecimenTextCommand : public QUndoCommand {
public:
  SetSpecimenTextCommand(SpecimenModel& model, int row, SpecimenModel::Column column, std::string after);
  void redo() override;
  void undo() override;

private:
  SpecimenModel& model_;
  int row_;
  SpecimenModel::Column column_;
  std::string before_, after_;
};

}  // namespace ms::gui
