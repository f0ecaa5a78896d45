#include "app/gui/project_document.h"

#include <QFileInfo>
#include <set>

#include "app/gui/landmark_commands.h"
#include "app/gui/specimen_commands.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"

namespace ms::gui {
namespace {

namespace fs = std::filesystem;

// Proposed points are not written to landmark files (no format has that state): only placed ones.
LandmarkList placedLandmarks(const Specimen& specimen, const LandmarkTemplate& landmarkTemplate) {
  LandmarkList list;
  for (int i = 0; i < landmarkTemplate.size(); ++i) {
    NamedLandmark landmark{landmarkTemplate.names[static_cast<size_t>(i)], std::nullopt};
    if (i < static_cast<int>(specimen.landmarks.size()) && specimen.landmarks[static_cast<size_t>(i)].state == PointState::Placed)
      landmark.position = specimen.landmarks[static_cast<size_t>(i)].position;
    list.push_back(landmark);
  }
  return list;
}

}  // namespace

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {
  model_.setEditHandler([this](int row, SpecimenModel::Column column, const std::string& text) {
    return editSpecimenText(row, column, text);
  });
  connect(&undoStack_, &QUndoStack::indexChanged, this, [this] { emit contentChanged(); });
}

QString ProjectDocument::displayName() const {
  return project_.file.empty() ? tr("Untitled") : QString::fromStdString(project_.file.filename().string());
}

void ProjectDocument::reset(Project project, std::vector<Specimen> specimens, bool modified) {
  undoStack_.clear();
  model_.take(0, model_.count());
  setAnalysis(nullptr);
  project_ = std::move(project);
  project_.specimens.clear();
  project_.landmarks.padDetails();
  for (Specimen& s : specimens) s.landmarks.resize(static_cast<size_t>(project_.landmarks.size()));
  emit templateChanged();
  model_.insert(0, std::move(specimens));
  if (modified) undoStack_.resetClean();  // no clean state in the history: the document counts as changed
  else undoStack_.setClean();
  emit fileChanged();
  emit contentChanged();
}

void ProjectDocument::setAnalysis(std::shared_ptr<const ProjectAnalysis> analysis) {
  if (analysis == analysis_) return;
  analysis_ = std::move(analysis);
  emit analysisChanged();
}

Project ProjectDocument::project() const {
  Project result = project_;
  result.specimens.clear();
  for (int i = 0; i < model_.count(); ++i) {
    const Specimen& s = model_.specimen(i);
    result.specimens.push_back({s.id, s.meshPath, s.group, s.landmarkPath});
  }
  return result;
}

void ProjectDocument::addSpecimens(std::vector<Specimen> specimens, const QString& text) {
  std::set<std::string> ids;
  for (int i = 0; i < model_.count(); ++i) ids.insert(model_.specimen(i).id);
  for (Specimen& s : specimens) {
    s.landmarks.resize(static_cast<size_t>(project_.landmarks.size()));
    // A second mesh with the same file name gets a distinct id (ids name output files).
    const std::string base = s.id.empty() ? std::string("specimen") : s.id;
    s.id = base;
    for (int k = 2; ids.count(s.id) != 0; ++k) s.id = base + "_" + std::to_string(k);
    ids.insert(s.id);
  }
  undoStack_.push(new AddSpecimensCommand(model_, std::move(specimens), text));
}

void ProjectDocument::setPoint(int specimen, int index, const AnnotatedPoint& point) {
  model_.setLandmark(specimen, index, point);
  emit pointChanged(specimen, index);
  emit contentChanged();
}

void ProjectDocument::setPoints(int specimen, SpecimenPoints points) {
  model_.setLandmarks(specimen, std::move(points));
  emit pointsChanged(specimen);
  emit contentChanged();
}

void ProjectDocument::setTemplate(const LandmarkTemplate& landmarkTemplate, const std::vector<SpecimenPoints>& points) {
  project_.landmarks = landmarkTemplate;
  project_.landmarks.padDetails();
  for (int i = 0; i < model_.count() && i < static_cast<int>(points.size()); ++i)
    model_.setLandmarks(i, points[static_cast<size_t>(i)]);
  emit templateChanged();
  emit contentChanged();
}

void ProjectDocument::editPoint(int specimen, int index, const AnnotatedPoint& before, const AnnotatedPoint& after,
                                const QString& text) {
  undoStack_.push(new SetLandmarkCommand(*this, specimen, index, before, after, text));
}

void ProjectDocument::editTemplate(const LandmarkTemplate& after, const std::vector<SpecimenPoints>& pointsAfter,
                                   const QString& text) {
  undoStack_.push(new EditTemplateCommand(*this, after, pointsAfter, text));
}

bool ProjectDocument::editSpecimenText(int row, SpecimenModel::Column column, const std::string& text) {
  const Specimen& s = model_.specimen(row);
  if ((column == SpecimenModel::IdColumn ? s.id : s.group) == text) return false;
  if (column == SpecimenModel::IdColumn) {
    // The same rules as the project file (ids name output files): refuse rather than save a broken project.
    if (text.empty() || text.find_first_of("/\\") != std::string::npos || text == "." || text == "..") return false;
    for (int i = 0; i < model_.count(); ++i)
      if (i != row && model_.specimen(i).id == text) return false;
  }
  undoStack_.push(new SetSpecimenTextCommand(model_, row, column, text));
  return true;
}

void ProjectDocument::save(const fs::path& file) {
  const fs::path target = fs::absolute(file).lexically_normal();
  const fs::path folder = target.parent_path();
  // Landmark files first: the project file must never name a file that is not there.
  std::vector<std::pair<int, fs::path>> written;
  for (int i = 0; i < model_.count(); ++i) {
    const Specimen& s = model_.specimen(i);
    fs::path path = s.landmarkPath;
    if (path.empty()) path = folder / "landmarks" / (s.id + ".csv");
    if (!s.landmarksModified && path == s.landmarkPath && fs::exists(path)) continue;
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    if (error) throw FileError(path.parent_path(), "cannot create the folder (" + error.message() + ").");
    writeLandmarks(path, placedLandmarks(s, project_.landmarks));
    written.emplace_back(i, path);
  }
  Project saved = project();
  saved.file = target;
  for (const auto& [row, path] : written) saved.specimens[static_cast<size_t>(row)].landmarks = path;
  saveProject(saved, target);
  for (const auto& [row, path] : written) model_.setLandmarkFile(row, path, false);
  project_.file = target;
  undoStack_.setClean();
  emit fileChanged();
}

}  // namespace ms::gui
