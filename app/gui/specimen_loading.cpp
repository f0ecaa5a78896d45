#include "app/gui/specimen_loading.h"

#include <algorithm>
#include <cctype>

#include "core/common/errors.h"
#include "core/project/project.h"
#include "core/project/specimen_landmarks.h"
#include "viz/io/mesh_loader.h"

namespace ms::gui {
namespace {

// Reads and checks one mesh; read errors land in specimen.loadError, cancellation propagates.
void readAndCheck(Specimen& specimen, const Progress& progress, std::vector<std::string>& failures) {
  try {
    progress.step(0.0, "Reading " + specimen.meshPath.filename().string());
    MeshReadInfo info;
    auto mesh = std::make_shared<TriangleMesh>(viz::loadMesh(specimen.meshPath, &info));
    if (meshFormatFromPath(specimen.meshPath) == MeshFormat::Ply) {
      for (ScalarField& field : readPlyVertexScalars(specimen.meshPath)) {
        if (field.values.size() == mesh->vertices.size()) {
          specimen.scalars.push_back(std::move(field));
        } else {
          info.notes.push_back("The vertex property '" + field.name + "' has " + std::to_string(field.values.size()) +
                               " values for " + std::to_string(mesh->vertices.size()) + " vertices; it cannot be shown.");
        }
      }
    }
    specimen.readInfo = std::move(info);
    progress.step(0.4, "Checking " + specimen.meshPath.filename().string());
    specimen.report = checkTopology(*mesh, {}, progress.sub(0.4, 1.0));
    specimen.mesh = std::move(mesh);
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

SpecimenLoadResult loadMeshSpecimens(const std::vector<std::filesystem::path>& files, const Progress& progress) {
  SpecimenLoadResult result;
  const double n = static_cast<double>(std::max<std::size_t>(files.size(), 1));
  for (std::size_t i = 0; i < files.size(); ++i) {
    Specimen specimen;
    specimen.id = files[i].stem().string();
    specimen.meshPath = files[i];
    readAndCheck(specimen, progress.sub(i / n, (i + 1) / n), result.failures);
    if (specimen.mesh) result.specimens.push_back(std::move(specimen));
  }
  progress.step(1.0, "Done");
  return result;
}

SpecimenLoadResult loadProjectSpecimens(const std::filesystem::path& projectFile, const Progress& progress) {
  progress.step(0.0, "Reading " + projectFile.filename().string());
  const Project project = loadProject(projectFile);
  SpecimenLoadResult result;
  const double n = static_cast<double>(std::max<std::size_t>(project.specimens.size(), 1));
  for (std::size_t i = 0; i < project.specimens.size(); ++i) {
    const SpecimenEntry& entry = project.specimens[i];
    Specimen specimen;
    specimen.id = entry.id;
    specimen.group = entry.group;
    specimen.meshPath = entry.mesh;
    readAndCheck(specimen, progress.sub(i / n, (i + 0.9) / n), result.failures);
    if (specimen.mesh && !entry.landmarks.empty()) {
      try {
        const auto positions = loadSpecimenLandmarks(entry, project.landmarks);
        for (std::size_t k = 0; k < positions.size(); ++k) {
          if (positions[k]) specimen.landmarks.push_back({project.landmarks.names[k], *positions[k]});
        }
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
