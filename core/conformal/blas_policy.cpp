#include "core/conformal/blas_policy.h"

#include <dlfcn.h>

namespace ms {
namespace {

struct BlasPolicy {
  std::string description;
  bool serializeCalls = false;
};

const BlasPolicy& blasPolicy() {
  static const BlasPolicy policy = [] {
    BlasPolicy result;
    using GetParallel = int (*)();
    using SetThreads = void (*)(int);
    using GetConfig = const char* (*)();
    const auto getParallel = reinterpret_cast<GetParallel>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
    if (getParallel == nullptr) {
      result.description = "system BLAS (not OpenBLAS)";
      return result;
    }
    if (const auto setThreads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
      setThreads(1);
    const auto getConfig = reinterpret_cast<GetConfig>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
    const int parallel = getParallel();
    result.serializeCalls = parallel == 0;
    result.description = std::string(getConfig != nullptr ? getConfig() : "OpenBLAS") +
                         (parallel == 0 ? " (sequential build: calls serialized)" : " (1 thread per call)");
    return result;
  }();
  return policy;
}

}  // namespace

const std::string& sparseSolverBlasDescription() { return blasPolicy().description; }

std::optional<std::unique_lock<std::mutex>> lockBlasIfNeeded() {
  static std::mutex blasMutex;
  if (!blasPolicy().serializeCalls) return std::nullopt;
  return std::unique_lock<std::mutex>(blasMutex);
}

}  // namespace ms
