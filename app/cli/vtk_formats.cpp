#include "app/cli/vtk_formats.h"

#include <cstring>
#include <string>

#include "app/cli/cli_module.h"
#include "app/cli/vtk_formats_abi.h"
#include "core/common/errors.h"

#ifndef MORPHOSPHERE_VTK_FORMATS_MODULE_NAME
#error "MORPHOSPHERE_VTK_FORMATS_MODULE_NAME (the module's file name) is set by app/cli/CMakeLists.txt"
#endif

namespace ms::cli::formats {
namespace {

namespace fs = std::filesystem;

// The module as the process found it: the table, or why there is none.
struct LoadedModule {
  fs::path path;
  const VtkFormatsTable* table = nullptr;
  std::string failure;
};

LoadedModule openModule() {
  LoadedModule module;
  OpenedModule opened = openCliModule(MORPHOSPHERE_VTK_FORMATS_MODULE_NAME, kVtkFormatsEntrySymbol);
  module.path = opened.path;
  if (opened.entry == nullptr) {
    module.failure = opened.failure;
    return module;
  }
  VtkFormatsEntry entry = nullptr;
  static_assert(sizeof entry == sizeof opened.entry, "a function pointer must fit the address dlsym returns");
  std::memcpy(&entry, &opened.entry, sizeof entry);
  const VtkFormatsTable* table = entry();
  if (table == nullptr || !sameLayout(*table) || table->loadMesh == nullptr || table->prepareVolume == nullptr) {
    closeCliModule(opened, "it was built for another version of morphosphere-cli (module ABI version " +
                               (table != nullptr ? std::to_string(table->abiVersion) : std::string("none")) + ", this CLI needs " +
                               std::to_string(kVtkFormatsAbiVersion) + " with the same type layout); rebuild both.");
    module.failure = opened.failure;
    return module;
  }
  module.table = table;  // the handle stays open for the rest of the process: the table points into it
  return module;
}

// The module's table, loaded on the first call (thread-safe) and kept, or a FileError about `file`.
const VtkFormatsTable& moduleFor(const fs::path& file) {
  static const LoadedModule module = openModule();
  if (module.table == nullptr) {
    throw FileError(file, "reading this format needs MorphoSphere's VTK formats module '" + module.path.string() +
                              "', which could not be loaded: " + module.failure);
  }
  return *module.table;
}

}  // namespace

fs::path vtkFormatsModulePath() { return cliModulePath(MORPHOSPHERE_VTK_FORMATS_MODULE_NAME); }

TriangleMesh loadMesh(const fs::path& path, MeshReadInfo* info) {
  const MeshFormat format = meshFormatFromPath(path);
  if (format != MeshFormat::Vtp && format != MeshFormat::Vtk) return readMesh(path, info);
  return moduleFor(path).loadMesh(path, info);
}

MeshLoader anyFormatLoader() {
  return [](const fs::path& path) { return loadMesh(path); };
}

viz::VolumePreparationResult prepareVolume(const fs::path& path, const viz::SurfaceExtractionOptions& extraction,
                                           const PreparationOptions& preparation, const Progress& progress) {
  return moduleFor(path).prepareVolume(path, extraction, preparation, progress);
}

}  // namespace ms::cli::formats
