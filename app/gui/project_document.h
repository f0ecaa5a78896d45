#pragma once
// The document: one project (file, landmark template, settings) and its specimens, each with its
// landmarks as exact surface points with a state (missing / proposed / placed). Every edit goes
// through the undo stack; changes are signalled per landmark. The last finished analysis run
// (ProjectAnalysis: surfaces, conformal maps, consensus, shape analysis) is kept beside them.
#include <QObject>
#include <QUndoStack>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/gui/specimen_model.h"
#include "core/project/project.h"

namespace ms {
class ProjectAnalysis;
}

namespace ms::gui {

class ProjectDocument : public QObject {
  Q_OBJECT
public:
  explicit ProjectDocument(QObject* parent = nullptr);

  SpecimenModel& specimens() { return model_; }
  const SpecimenModel& specimens() const { return model_; }
  QUndoStack& undoStack() { return undoStack_; }
  const LandmarkTemplate& landmarkTemplate() const { return project_.landmarks; }
  const std::filesystem::path& file() const { return project_.file; }  // empty: never saved
  const ProjectSettings& settings() const { return project_.settings; }
  // "project.json" or "Untitled".
  QString displayName() const;
  bool isModified() const { return !undoStack_.isClean(); }

  // Replaces everything (New, Open, Recover); the undo stack starts clean unless `modified`.
  void reset(Project project, std::vector<Specimen> specimens, bool modified = false);
  // The project as it would be saved to `file` (specimens' entries from the list).
  Project project() const;

  // Appends specimens (opened meshes): their landmarks sized to the template, ids made unique. Undoable.
  void addSpecimens(std::vector<Specimen> specimens, const QString& text);

  // Direct edits, no undo: for the undo commands and for live previews while dragging.
  const SpecimenPoints& points(int specimen) const { return model_.specimen(specimen).landmarks; }
  void setPoint(int specimen, int index, const AnnotatedPoint& point);
  void setPoints(int specimen, SpecimenPoints points);
  void setTemplate(const LandmarkTemplate& landmarkTemplate, const std::vector<SpecimenPoints>& points);

  // Undoable edits (one undo step each).
  void editPoint(int specimen, int index, const AnnotatedPoint& before, const AnnotatedPoint& after, const QString& text);
  void editTemplate(const LandmarkTemplate& after, const std::vector<SpecimenPoints>& pointsAfter, const QString& text);

  // The last finished analysis of this document (null: none since it was opened). It describes the
  // document as it was when the run started; later edits do not change it.
  const std::shared_ptr<const ProjectAnalysis>& analysis() const { return analysis_; }
  void setAnalysis(std::shared_ptr<const ProjectAnalysis> analysis);

  // Writes every changed or new landmark file (the project's format; new ones as
  // <project folder>/landmarks/<id>.csv) and then the project file, each atomically. The undo stack
  // becomes clean. Throws ms::Error; nothing is marked saved when it throws.
  void save(const std::filesystem::path& file);

signals:
  void pointChanged(int specimen, int index);
  void pointsChanged(int specimen);  // several at once (import, proposal)
  void templateChanged();
  void fileChanged();
  void contentChanged();  // anything that autosave must capture
  void analysisChanged();

private:
  bool editSpecimenText(int row, SpecimenModel::Column column, const std::string& text);

  Project project_;  // file, template, settings (the specimens live in model_)
  SpecimenModel model_;
  QUndoStack undoStack_;
  std::shared_ptr<const ProjectAnalysis> analysis_;
};

}  // namespace ms::gui
