#include "app/gui/landmark_commands.h"

namespace ms::gui {

SetLandmarkCommand::SetLandmarkCommand(ProjectDocument& document, int specimen, int index, AnnotatedPoint before,
                                       AnnotatedPoint after, const QString& text)
    : QUndoCommand(text), document_(document), specimen_(specimen), index_(index), before_(before), after_(after) {}

void SetLandmarkCommand::redo() { document_.setPoint(specimen_, index_, after_); }
void SetLandmarkCommand::undo() { document_.setPoint(specimen_, index_, before_); }

SetSpecimenLandmarksCommand::SetSpecimenLandmarksCommand(ProjectDocument& document, int specimen, SpecimenPoints after,
                                                         const QString& text)
    : QUndoCommand(text), document_(document), specimen_(specimen), before_(document.points(specimen)),
      after_(std::move(after)) {}

void SetSpecimenLandmarksCommand::redo() { document_.setPoints(specimen_, after_); }
void SetSpecimenLandmarksCommand::undo() { document_.setPoints(specimen_, before_); }

EditTemplateCommand::EditTemplateCommand(ProjectDocument& document, LandmarkTemplate after,
                                         std::vector<SpecimenPoints> pointsAfter, const QString& text)
    : QUndoCommand(text), document_(document), before_(document.landmarkTemplate()), after_(std::move(after)),
      pointsAfter_(std::move(pointsAfter)) {
  for (int i = 0; i < document.specimens().count(); ++i) pointsBefore_.push_back(document.points(i));
}

void EditTemplateCommand::redo() { document_.setTemplate(after_, pointsAfter_); }
void EditTemplateCommand::undo() { document_.setTemplate(before_, pointsBefore_); }

SetSpecimenTextCommand::SetSpecimenTextCommand(SpecimenModel& model, int row, SpecimenModel::Column column,
                                               std::string after)
    : QUndoCommand(QObject::tr("Edit %1").arg(column == SpecimenModel::IdColumn ? QObject::tr("id") : QObject::tr("group"))),
      model_(model), row_(row), column_(column),
      before_(column == SpecimenModel::IdColumn ? model.specimen(row).id : model.specimen(row).group),
      after_(std::move(after)) {}

void SetSpecimenTextCommand::redo() { model_.setText(row_, column_, after_); }
void SetSpecimenTextCommand::undo() { model_.setText(row_, column_, before_); }

}  // namespace ms::gui
