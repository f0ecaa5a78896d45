#include "app/cli/vtk_formats.h"

#include <dlfcn.h>

#include <cstring>
#include <string>
#include <system_error>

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

std::string dlFailure(const char* what) {
  const char* reason = dlerror();
  return std::string(what) + (reason != nullptr ? std::string(": ") + reason : std::string());
}

LoadedModule openModule() {
  LoadedModule module;
  try {
    module.path = vtkFormatsModulePath();
  } catch (const FileError& e) {
    module.failure = e.what();
    return module;
  }
  dlerror();  // clear a stale message
  void* handle = dlopen(module.path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    module.failure = dlFailure("dlopen failed");
    return module;
  }
  void* symbol = dlsym(handle, kVtkFormatsEntrySymbol);
  if (symbol == nullptr) {
    module.failure = dlFailure((std::string("it has no entry point ") + kVtkFormatsEntrySymbol).c_str());
    dlclose(handle);
    return module;
  }
  VtkFormatsEntry entry = nullptr;
  static_assert(sizeof entry == sizeof symbol, "a function pointer must fit the address dlsym returns");
  std::memcpy(&entry, &symbol, sizeof entry);
  const VtkFormatsTable* table = entry();
  if (table == nullptr || !sameLayout(*table) || table->loadMesh == nullptr || table->prepareVolume == nullptr) {
    module.failure = "it was built for another version of morphosphere-cli (module ABI version " +
                     (table != nullptr ? std::to_string(table->abiVersion) : std::string("none")) + ", this CLI needs " +
                     std::to_string(kVtkFormatsAbiVersion) + " with the same type layout); rebuild both.";
    dlclose(handle);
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

fs::path vtkFormatsModulePath() {
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (error || !executable.is_absolute()) {
    throw FileError("/proc/self/exe", "cannot find the running executable, so not its VTK formats module either: " +
                                          (error ? error.message() : std::string("not an absolute path")) + ".");
  }
  return (executable.parent_path() / ".." / "lib" / MORPHOSPHERE_VTK_FORMATS_MODULE_NAME).lexically_normal();
}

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
