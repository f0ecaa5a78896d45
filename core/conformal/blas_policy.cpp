#include "core/conformal/blas_policy.h"

#include <dlfcn.h>

#include "core/conformal/inline_openmp_regions.h"

namespace ms {
namespace {

// CHOLMOD's supernodal factorization wraps small loops (several per supernode) in OpenMP regions
// with a compiled-in num_threads(4) that OMP_NUM_THREADS cannot lower: on a 2-core machine, four
// threads waking and spinning per region, a quarter of the brain map in futex wake-ups and yields.
// Normally those regions run inline (inline_openmp_regions.h). Where that definition is not the
// one in effect, max-active-levels 0 keeps every region on the calling thread; GCC 12's libgomp
// keeps that setting per thread (a new std::thread starts from the defaults), so it is applied in
// every thread that calls CHOLMOD. libgomp is reached without linking OpenMP.
using SetMaxActiveLevels = void (*)(int);

SetMaxActiveLevels openMpSetMaxActiveLevels() {
  static const auto function = reinterpret_cast<SetMaxActiveLevels>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
  return function;
}

void keepThisThreadsOpenMpRegionsSerial() {
  if (openMpRegionsRunInline()) return;  // no team is ever made (inline_openmp_regions.h)
  thread_local bool applied = false;
  if (applied) return;
  if (const SetMaxActiveLevels setLevels = openMpSetMaxActiveLevels()) setLevels(0);
  applied = true;
}

struct BlasPolicy {
  std::string description;
  bool serializeCalls = false;
};

const BlasPolicy& blasPolicy() {
  static const BlasPolicy policy = [] {
    BlasPolicy result;
    const std::string openMp = openMpRegionsRunInline()                ? "; CHOLMOD's OpenMP regions inline"
                               : openMpSetMaxActiveLevels() != nullptr ? "; CHOLMOD's OpenMP regions serial"
                                                                       : "";
    using GetParallel = int (*)();
    using SetThreads = void (*)(int);
    using GetConfig = const char* (*)();
    const auto getParallel = reinterpret_cast<GetParallel>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
    if (getParallel == nullptr) {
      result.description = "system BLAS (not OpenBLAS)" + openMp;
      return result;
    }
    if (const auto setThreads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
      setThreads(1);
    // With one thread per call the pool that OpenBLAS started at load time is never used, but it
    // spins in sched_yield for its first ~0.1 s: a second core lost at the start of every map. A
    // one-thread call never restarts it (only a later set_num_threads above 1 would).
    using Shutdown = int (*)();
    if (const auto shutdown = reinterpret_cast<Shutdown>(dlsym(RTLD_DEFAULT, "blas_thread_shutdown_"))) shutdown();
    const auto getConfig = reinterpret_cast<GetConfig>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
    const int parallel = getParallel();
    result.serializeCalls = parallel == 0;
    result.description = std::string(getConfig != nullptr ? getConfig() : "OpenBLAS") +
                         (parallel == 0 ? " (sequential build: calls serialized)" : " (1 thread per call)") + openMp;
    return result;
  }();
  return policy;
}

}  // namespace

const std::string& sparseSolverBlasDescription() { return blasPolicy().description; }

std::optional<std::unique_lock<std::mutex>> prepareBlasCall() {
  keepThisThreadsOpenMpRegionsSerial();
  static std::mutex blasMutex;
  if (!blasPolicy().serializeCalls) return std::nullopt;
  return std::unique_lock<std::mutex>(blasMutex);
}

}  // namespace ms
