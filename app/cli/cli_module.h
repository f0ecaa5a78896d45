#pragma once
// dlopen() of a module beside the CLI (<directory of the executable>/../lib/<file name>), shared by the
// VTK formats module (vtk_formats.h) and the rendering module (render_command.cpp).
#include <filesystem>
#include <string>

namespace ms::cli {

struct OpenedModule {
  std::filesystem::path path;
  void* handle = nullptr;   // kept open for the rest of the process when entry is set
  void* entry = nullptr;    // the exported symbol
  std::string failure;      // why there is no entry
};

// Opens <bin>/../lib/<fileName> and looks up `symbol`; on failure `entry` is null and `failure` says why.
OpenedModule openCliModule(const std::string& fileName, const char* symbol);

// Closes a module whose table turned out unusable.
void closeCliModule(OpenedModule& module, const std::string& failure);

// <directory of the running executable>/../lib/<fileName>. Throws FileError when /proc/self/exe is unreadable.
std::filesystem::path cliModulePath(const std::string& fileName);

}  // namespace ms::cli
