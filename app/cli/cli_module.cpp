#include "app/cli/cli_module.h"

#include <dlfcn.h>

#include <system_error>

#include "core/common/errors.h"

namespace ms::cli {
namespace {

std::string dlFailure(const std::string& what) {
  const char* reason = dlerror();
  return what + (reason != nullptr ? std::string(": ") + reason : std::string());
}

}  // namespace

std::filesystem::path cliModulePath(const std::string& fileName) {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error || !executable.is_absolute()) {
    throw FileError("/proc/self/exe", "cannot find the running executable, so not its modules either: " +
                                          (error ? error.message() : std::string("not an absolute path")) + ".");
  }
  return (executable.parent_path() / ".." / "lib" / fileName).lexically_normal();
}

OpenedModule openCliModule(const std::string& fileName, const char* symbol) {
  OpenedModule module;
  try {
    module.path = cliModulePath(fileName);
  } catch (const FileError& e) {
    module.failure = e.what();
    return module;
  }
  dlerror();  // clear a stale message
  module.handle = dlopen(module.path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (module.handle == nullptr) {
    module.failure = dlFailure("dlopen failed");
    return module;
  }
  module.entry = dlsym(module.handle, symbol);
  if (module.entry == nullptr) closeCliModule(module, dlFailure(std::string("it has no entry point ") + symbol));
  return module;
}

void closeCliModule(OpenedModule& module, const std::string& failure) {
  module.failure = failure;
  module.entry = nullptr;
  if (module.handle != nullptr) dlclose(module.handle);
  module.handle = nullptr;
}

}  // namespace ms::cli
