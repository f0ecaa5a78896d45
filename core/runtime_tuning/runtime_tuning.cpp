#include "core/runtime_tuning/runtime_tuning.h"

#include <dlfcn.h>

// libgomp's signature (GCC's omp-builtins.def): the outlined region body, its data, the requested
// thread count and flags. With no team, the body's omp_get_thread_num() is 0 and
// omp_get_num_threads() is 1, so its worksharing loops cover their whole range.
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned /*threads*/, unsigned /*flags*/) {
  body(data);
}

namespace ms {
namespace {

using SetMaxActiveLevels = void (*)(int);

SetMaxActiveLevels openMpSetMaxActiveLevels() {
  static const auto function = reinterpret_cast<SetMaxActiveLevels>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
  return function;
}

void applyOpenBlasPolicy() {
  using SetThreads = void (*)(int);
  using Shutdown = int (*)();
  if (dlsym(RTLD_DEFAULT, "openblas_get_parallel") == nullptr) return;  // not OpenBLAS
  if (const auto setThreads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    setThreads(1);
  // A one-thread call never restarts the pool (only a later set_num_threads above 1 would).
  if (const auto shutdown = reinterpret_cast<Shutdown>(dlsym(RTLD_DEFAULT, "blas_thread_shutdown_"))) shutdown();
}

// Linking the library applies the policy before main.
const bool appliedAtStart = (applyOpenBlasPolicy(), true);

}  // namespace

void applyRuntimeTuning() {
  static const bool applied = (applyOpenBlasPolicy(), true);
  (void)applied;
  (void)appliedAtStart;
}

bool openMpRegionsRunInline() {
  static const bool inlineRegions = dlsym(RTLD_DEFAULT, "GOMP_parallel") == reinterpret_cast<void*>(&GOMP_parallel);
  return inlineRegions;
}

}  // namespace ms

// The hooks ms_core_conformal looks for (weak references there): what this process's tuning is,
// and the per-thread fallback before a CHOLMOD call.
extern "C" const char* ms_runtime_tuning_openmp_note() {
  return ms::openMpRegionsRunInline()             ? "; CHOLMOD's OpenMP regions inline"
         : ms::openMpSetMaxActiveLevels() != nullptr ? "; CHOLMOD's OpenMP regions serial"
                                                     : "";
}

extern "C" void ms_runtime_tuning_before_solver_call() {
  if (ms::openMpRegionsRunInline()) return;  // no team is ever made
  thread_local bool applied = false;
  if (applied) return;
  if (const ms::SetMaxActiveLevels setLevels = ms::openMpSetMaxActiveLevels()) setLevels(0);
  applied = true;
}
