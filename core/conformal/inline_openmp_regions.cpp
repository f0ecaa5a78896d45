#include "core/conformal/inline_openmp_regions.h"

#include <dlfcn.h>

// libgomp's signature (GCC's omp-builtins.def): the outlined region body, its data, the requested
// thread count and flags. With no team, the body's omp_get_thread_num() is 0 and
// omp_get_num_threads() is 1, so its worksharing loops cover their whole range.
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned /*threads*/, unsigned /*flags*/) {
  body(data);
}

namespace ms {

bool openMpRegionsRunInline() {
  static const bool inlineRegions = dlsym(RTLD_DEFAULT, "GOMP_parallel") == reinterpret_cast<void*>(&GOMP_parallel);
  return inlineRegions;
}

}  // namespace ms
