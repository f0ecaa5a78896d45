#pragma once
// Loading specimens for the GUI, on a worker thread: read each mesh, check its topology, read its
// landmarks. A file that cannot be read is reported, the others still load; cancelling throws.
#include <filesystem>
#include <string>
#include <vector>

#include "app/gui/specimen.h"
#include "core/common/progress.h"
#include "core/project/project.h"

namespace ms::gui {

struct SpecimenLoadResult {
  Project project;                    // loadProjectSpecimens: the project read (its specimens are `specimens`)
  std::vector<Specimen> specimens;    // in input order; unreadable project entries included
  std::vector<std::string> failures;  // one sentence per file that could not be read
};

// True for project files (".json"); everything else is opened as a mesh.
bool isProjectFile(const std::filesystem::path& path);

// Meshes given one by one: the specimen id is the file name without extension. checkTopology
// false: the report is left empty for a later check (the surface can be shown before it ends).
SpecimenLoadResult loadMeshSpecimens(const std::vector<std::filesystem::path>& files, const Progress& progress,
                                     bool checkTopology = true);

// A landmark file's positions put onto the specimen's surface (exact closest points), in template
// order; names not in the template throw InvalidInputError naming them. Far moves become notes.
SpecimenPoints landmarksOnSurface(const TriangleMesh& mesh, const LandmarkList& list, const LandmarkTemplate& landmarkTemplate,
                                  const std::string& context, std::vector<std::string>* notes = nullptr);

// Meshes at known entries (id, group, landmark file path kept; landmarks not read), e.g. for recovery.
SpecimenLoadResult loadSpecimenMeshes(const std::vector<SpecimenEntry>& entries, const Progress& progress);

// Every specimen of a project, with its group and landmarks. Throws InvalidInputError / FileError
// when the project itself is unusable.
SpecimenLoadResult loadProjectSpecimens(const std::filesystem::path& projectFile, const Progress& progress);

}  // namespace ms::gui
