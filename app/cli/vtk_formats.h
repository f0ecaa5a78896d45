#pragma once
// The CLI's access to the VTK-backed formats (.vtp, legacy .vtk, volumes). They live in a module,
// <directory of morphosphere-cli>/../lib/libmorphosphere-vtk-formats.so, that is dlopen()ed the first
// time such a file is read and kept for the rest of the process; every other format is read by the
// core without loading VTK. A missing or unusable module is a FileError naming the file being read,
// the module and the loader's reason.
#include <filesystem>

#include "core/common/progress.h"
#include "core/io/mesh_io.h"
#include "core/prepare/prepare_surface.h"
#include "viz/volume/types/volume_types.h"

namespace ms::cli::formats {

// As viz::loadMesh: .vtp and .vtk through the module, every other extension by ms::readMesh.
TriangleMesh loadMesh(const std::filesystem::path& path, MeshReadInfo* info = nullptr);

// As viz::anyFormatLoader: a MeshLoader for every supported format, loading the module when needed.
MeshLoader anyFormatLoader();

// As viz::prepareVolume, through the module.
viz::VolumePreparationResult prepareVolume(const std::filesystem::path& path, const viz::SurfaceExtractionOptions& extraction,
                                           const PreparationOptions& preparation, const Progress& progress);

// Where the module is looked for: <directory of the running executable>/../lib/<module file name>.
// Throws FileError when the executable's path cannot be found (/proc/self/exe).
std::filesystem::path vtkFormatsModulePath();

}  // namespace ms::cli::formats
