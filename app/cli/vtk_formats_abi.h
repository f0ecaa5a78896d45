#pragma once
// The interface between morphosphere-cli and its VTK formats module (libmorphosphere-vtk-formats.so,
// built from app/cli/vtk_formats_module/), which the CLI dlopen()s only when it reads a VTK-backed
// format (app/cli/vtk_formats.h), so that no other command pays for loading VTK at start-up.
// Both sides are compiled from this header by the same compiler in the same build, so C++ types and
// ms:: exceptions cross it; the version and the layout sizes reject a module from another build.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "core/common/progress.h"
#include "core/io/mesh_io.h"
#include "core/mesh/triangle_mesh.h"
#include "core/prepare/prepare_surface.h"
#include "viz/volume/types/volume_types.h"

namespace ms::cli {

// Bump on every change of VtkFormatsTable or of the signatures of its functions.
inline constexpr std::uint32_t kVtkFormatsAbiVersion = 1;

// The name of the module's one exported symbol, an extern "C" VtkFormatsEntry.
inline constexpr const char* kVtkFormatsEntrySymbol = "morphosphere_vtk_formats";

struct VtkFormatsTable {
  std::uint32_t abiVersion = 0;
  // sizeof of the table and of the types that cross the boundary, as the module was compiled.
  std::size_t tableSize = 0;
  std::size_t meshSize = 0;
  std::size_t meshReadInfoSize = 0;
  std::size_t progressSize = 0;
  std::size_t extractionOptionsSize = 0;
  std::size_t preparationOptionsSize = 0;
  std::size_t volumePreparationResultSize = 0;
  // viz::loadMesh: .vtp and legacy .vtk (throws FileError / ParseError).
  TriangleMesh (*loadMesh)(const std::filesystem::path& path, MeshReadInfo* info) = nullptr;
  // viz::prepareVolume: readVolume + extractSurface + prepareSurface.
  viz::VolumePreparationResult (*prepareVolume)(const std::filesystem::path& path,
                                                const viz::SurfaceExtractionOptions& extraction,
                                                const PreparationOptions& preparation, const Progress& progress) = nullptr;
};

// The version and sizes of this side of the boundary (the functions are left empty).
constexpr VtkFormatsTable vtkFormatsLayout() {
  VtkFormatsTable t;
  t.abiVersion = kVtkFormatsAbiVersion;
  t.tableSize = sizeof(VtkFormatsTable);
  t.meshSize = sizeof(TriangleMesh);
  t.meshReadInfoSize = sizeof(MeshReadInfo);
  t.progressSize = sizeof(Progress);
  t.extractionOptionsSize = sizeof(viz::SurfaceExtractionOptions);
  t.preparationOptionsSize = sizeof(PreparationOptions);
  t.volumePreparationResultSize = sizeof(viz::VolumePreparationResult);
  return t;
}

// True when `module` was compiled with the same version and layout as this side.
constexpr bool sameLayout(const VtkFormatsTable& module) {
  constexpr VtkFormatsTable here = vtkFormatsLayout();
  return module.abiVersion == here.abiVersion && module.tableSize == here.tableSize && module.meshSize == here.meshSize &&
         module.meshReadInfoSize == here.meshReadInfoSize && module.progressSize == here.progressSize &&
         module.extractionOptionsSize == here.extractionOptionsSize &&
         module.preparationOptionsSize == here.preparationOptionsSize &&
         module.volumePreparationResultSize == here.volumePreparationResultSize;
}

using VtkFormatsEntry = const VtkFormatsTable* (*)();

}  // namespace ms::cli
