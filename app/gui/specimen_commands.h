#pragma once
// Undoable edits of the specimen list.
#include <QUndoCommand>
#include <vector>

#include "app/gui/specimen_model.h"

namespace ms::gui {

// Appends specimens (after opening files); undo takes them out again.
class AddSpecimensCommand : public QUndoCommand {
public:
  AddSpecimensCommand(SpecimenModel& model, std::vector<Specimen> specimens, const QString& text);
  void redo() override;
  void undo() override;

private:
  SpecimenModel& model_;
  std::vector<Specimen> specimens_;  // held here while undone
  int row_ = 0;
  int count_ = 0;
};

// Removes one specimen; undo puts it back at the same row.
class RemoveSpecimenCommand : public QUndoCommand {
public:
  RemoveSpecimenCommand(SpecimenModel& model, int row);
  void redo() override;
  void undo() override;

private:
  SpecimenModel& model_;
  int row_;
  std::vector<Specimen> removed_;
};

// Replaces one specimen (e.g. by its prepared surface); undo puts the original back unchanged.
class ReplaceSpecimenCommand : public QUndoCommand {
public:
  ReplaceSpecimenCommand(SpecimenModel& model, int row, Specimen replacement, const QString& text);
  void redo() override;
  void undo() override;

private:
  SpecimenModel& model_;
  int row_;
  Specimen held_;  // the one not in the model: the replacement before redo, the original after it
};

}  // namespace ms::gui
