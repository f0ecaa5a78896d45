#include "app/gui/specimen_loading.h"

#include <algorithm>
#include <cctype>

#include "core/common/errors.h"
#include "core/landmarks/landmark_projection.h"
#include "core/project/project.h"
#include "core/project/specimen_landmarks.h"
#include "viz/io/mesh_loader.h"

namespace ms::gui {
namespace {

// The mesh reader lists every vertex property besides x, y, z as ignored; those read as vertex
// fields (offered under View > Colour By) are not ignored, so only the others stay in the note.
void dropShownProperties(std::vector<std::string>& notes, const std::vector<ScalarField>& fields) {
  const std::string prefix = "Ignored vertex properties: ";
  for (auto it = notes.begin(); it != notes.end(); ++it) {
    if (it->rfind(prefix, 0) != 0) continue;
    std::string list = it->substr(prefix.size());
    if (!list.empty() && list.back() == '.') list.pop_back();
    std::string kept;
    size_t start = 0;
    while (start <= list.size()) {
      const size_t end = std::min(list.find(", ", start), list.size());
      const std::string name = list.substr(start, end - start);
      const bool shown = std::any_of(fields.begin(), fields.end(), [&](const ScalarField& f) { return f.name == name; });
      if (!name.empty() && !shown) kept += (kept.empty() ? "" : ", ") + name;
      start = end + 2;
    }
    if (kept.empty()) notes.erase(it);
    else *it = prefix + kept + ".";
    return;
  }
}

// Reads and checks one mesh, and prepares its view when `prepareView` (for the specimen shown
// first); read errors land in specimen.loadError, cancellation propagates.
void readAndCheck(Specimen& specimen, const Progress& progress, std::vector<std::string>& failures, bool check,
                  bool prepareView) {
  try {
    progress.step(0.0, "Reading " + specimen.meshPath.filename().string());
    MeshReadInfo info;
    auto mesh = std::make_shared<TriangleMesh>(viz::loadMesh(specimen.meshPath, &info));
    // The fields are a second pass over the file: only when the reader saw properties besides x, y, z.
    const bool extraProperties = std::any_of(info.notes.begin(), info.notes.end(), [](const std::string& note) {
      return note.rfind("Ignored vertex properties: ", 0) == 0;
    });
    if (meshFormatFromPath(specimen.meshPath) == MeshFormat::Ply && extraProperties) {
      std::vector<ScalarField> fields = readPlyVertexScalars(specimen.meshPath);
      dropShownProperties(info.notes, fields);
      for (ScalarField& field : fields) {
        if (field.values.size() == mesh->vertices.size()) {
          specimen.scalars.push_back(std::move(field));
        } else {
          info.notes.push_back("The vertex property '" + field.name + "' has " + std::to_string(field.values.size()) +
                               " values for " + std::to_string(mesh->vertices.size()) + " vertices; it cannot be shown.");
        }
      }
    }
    specimen.readInfo = std::move(info);
    if (check) {
      progress.step(0.4, "Checking " + specimen.meshPath.filename().string());
      specimen.report = checkTopology(*mesh, {}, progress.sub(0.4, 1.0));
    }
    specimen.mesh = std::move(mesh);
    if (prepareView) {
      progress.step(check ? 0.95 : 0.5, "Preparing the view of " + specimen.meshPath.filename().string());
      specimen.preparedForView = std::make_shared<PreparedForView>(
          PreparedForView{specimen.mesh, viz::PreparedSurface(*specimen.mesh)});
    }
  } catch (const CancelledError&) {
    throw;
  } catch (const Error& e) {
    specimen.loadError = e.what();
    failures.push_back(e.what());
  }
}

}  // namespace

bool isProjectFile(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".json";
}

SpecimenLoadResult loadMeshSpecimens(const std::vector<std::filesystem::path>& files, const Progress& progress,
                                     bool checkTopology) {
  SpecimenLoadResult result;
  const double n = static_cast<double>(std::max<std::size_t>(files.size(), 1));
  for (std::size_t i = 0; i < files.size(); ++i) {
    Specimen specimen;
    specimen.id = files[i].stem().string();
    specimen.meshPath = files[i];
    readAndCheck(specimen, progress.sub(i / n, (i + 1) / n), result.failures, checkTopology, result.specimens.empty());
    if (specimen.mesh) result.specimens.push_back(std::move(specimen));
  }
  progress.step(1.0, "Done");
  return result;
}

SpecimenPoints landmarksOnSurface(const TriangleMesh& mesh, const LandmarkList& list, const LandmarkTemplate& landmarkTemplate,
                                  const std::string& context, std::vector<std::string>* notes) {
  const LandmarkProjectionResult projected = projectLandmarks(mesh, list, landmarkTemplate, {}, context);
  SpecimenPoints points(static_cast<size_t>(landmarkTemplate.size()));
  for (size_t k = 0; k < points.size(); ++k) {
    const auto& entry = projected.landmarks.entries[k];
    if (entry) points[k] = {PointState::Placed, entry->surface, entry->position};
  }
  if (notes != nullptr) notes->insert(notes->end(), projected.warnings.begin(), projected.warnings.end());
  return points;
}

SpecimenLoadResult loadSpecimenMeshes(const std::vector<SpecimenEntry>& entries, const Progress& progress) {
  SpecimenLoadResult result;
  const double n = static_cast<double>(std::max<std::size_t>(entries.size(), 1));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    Specimen specimen;
    specimen.id = entries[i].id;
    specimen.group = entries[i].group;
    specimen.meshPath = entries[i].mesh;
    specimen.landmarkPath = entries[i].landmarks;
    readAndCheck(specimen, progress.sub(i / n, (i + 1) / n), result.failures, /*check=*/true, i == 0);
    result.specimens.push_back(std::move(specimen));
  }
  progress.step(1.0, "Done");
  return result;
}

SpecimenLoadResult loadProjectSpecimens(const std::filesystem::path& projectFile, const Progress& progress) {
  progress.step(0.0, "Reading " + projectFile.filename().string());
  SpecimenLoadResult result;
  result.project = loadProject(projectFile);
  const Project& project = result.project;
  const double n = static_cast<double>(std::max<std::size_t>(project.specimens.size(), 1));
  for (std::size_t i = 0; i < project.specimens.size(); ++i) {
    const SpecimenEntry& entry = project.specimens[i];
    Specimen specimen;
    specimen.id = entry.id;
    specimen.group = entry.group;
    specimen.meshPath = entry.mesh;
    specimen.landmarkPath = entry.landmarks;
    specimen.landmarks.resize(static_cast<size_t>(project.landmarks.size()));
    readAndCheck(specimen, progress.sub(i / n, (i + 0.9) / n), result.failures, /*check=*/true, i == 0);
    if (specimen.mesh && !entry.landmarks.empty()) {
      try {
        specimen.landmarks = landmarksOnSurface(*specimen.mesh, loadSpecimenLandmarkList(entry, project.landmarks),
                                                project.landmarks, "specimen '" + entry.id + "'", &specimen.landmarkNotes);
      } catch (const CancelledError&) {
        throw;
      } catch (const Error& e) {
        specimen.loadError = e.what();
        result.failures.push_back(e.what());
      }
    }
    result.specimens.push_back(std::move(specimen));
  }
  progress.step(1.0, "Done");
  return result;
}

}  // namespace ms::gui
