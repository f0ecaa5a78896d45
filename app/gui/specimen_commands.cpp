#include "app/gui/specimen_commands.h"

namespace ms::gui {

AddSpecimensCommand::AddSpecimensCommand(SpecimenModel& model, std::vector<Specimen> specimens, const QString& text)
    : QUndoCommand(text), model_(model), specimens_(std::move(specimens)), count_(static_cast<int>(specimens_.size())) {}

void AddSpecimensCommand::redo() {
  row_ = model_.count();
  model_.insert(row_, std::move(specimens_));
  specimens_.clear();
}

void AddSpecimensCommand::undo() { specimens_ = model_.take(row_, count_); }

RemoveSpecimenCommand::RemoveSpecimenCommand(SpecimenModel& model, int row)
    : QUndoCommand(QObject::tr("Remove %1").arg(QString::fromStdString(model.specimen(row).id))),
      model_(model),
      row_(row) {}

void RemoveSpecimenCommand::redo() { removed_ = model_.take(row_, 1); }

void RemoveSpecimenCommand::undo() {
  model_.insert(row_, std::move(removed_));
  removed_.clear();
}

ReplaceSpecimenCommand::ReplaceSpecimenCommand(SpecimenModel& model, int row, Specimen replacement, const QString& text)
    : QUndoCommand(text), model_(model), row_(row), held_(std::move(replacement)) {}

void ReplaceSpecimenCommand::redo() { held_ = model_.replace(row_, std::move(held_)); }

void ReplaceSpecimenCommand::undo() { held_ = model_.replace(row_, std::move(held_)); }

}  // namespace ms::gui
