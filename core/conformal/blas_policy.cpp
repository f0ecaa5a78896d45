#include "core/conformal/blas_policy.h"

#include <dlfcn.h>

// Defined by ms_core_runtime_tuning when the program links it (core/runtime_tuning/runtime_tuning.h);
// weak, so that this module alone changes nothing in the process's OpenMP or BLAS.
extern "C" const char* ms_runtime_tuning_openmp_note() __attribute__((weak));
extern "C" void ms_runtime_tuning_before_solver_call() __attribute__((weak));

namespace ms {
namespace {

struct BlasPolicy {
  std::string description;
  bool serializeCalls = false;
};

// What the process's BLAS is and does; read only (the runtime tuning, if linked, set it up).
const BlasPolicy& blasPolicy() {
  static const BlasPolicy policy = [] {
    BlasPolicy result;
    const std::string openMp = ms_runtime_tuning_openmp_note != nullptr ? ms_runtime_tuning_openmp_note()
                                                                        : "; OpenMP as the program set it up";
    using GetInt = int (*)();
    using GetConfig = const char* (*)();
    const auto getParallel = reinterpret_cast<GetInt>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
    if (getParallel == nullptr) {
      result.description = "system BLAS (not OpenBLAS)" + openMp;
      return result;
    }
    const auto getConfig = reinterpret_cast<GetConfig>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
    const auto getThreads = reinterpret_cast<GetInt>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    const int parallel = getParallel();
    const int threads = getThreads != nullptr ? getThreads() : 0;
    // OpenBLAS's sequential build is not safe to call from two threads at once.
    result.serializeCalls = parallel == 0;
    result.description = std::string(getConfig != nullptr ? getConfig() : "OpenBLAS") +
                         (parallel == 0   ? " (sequential build: calls serialized)"
                          : threads == 1 ? " (1 thread per call)"
                                         : " (" + std::to_string(threads) + " threads per call)") +
                         openMp;
    return result;
  }();
  return policy;
}

}  // namespace

const std::string& sparseSolverBlasDescription() { return blasPolicy().description; }

std::optional<std::unique_lock<std::mutex>> prepareBlasCall() {
  if (ms_runtime_tuning_before_solver_call != nullptr) ms_runtime_tuning_before_solver_call();
  static std::mutex blasMutex;
  if (!blasPolicy().serializeCalls) return std::nullopt;
  return std::unique_lock<std::mutex>(blasMutex);
}

}  // namespace ms
