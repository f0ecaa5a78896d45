// A program that links ms_core_conformal without ms_core_runtime_tuning: computing a map changes
// nothing process-wide. OpenMP's GOMP_parallel stays libgomp's and OpenBLAS keeps the thread
// count the program had (the tuned case is InlineOpenMpRegions.AreTheOnesCholmodCallsInThisProgram).
#include <gtest/gtest.h>
#include <dlfcn.h>

#include <string>

#include "core/conformal/blas_policy.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/mesh/icosphere.h"

namespace ms {
namespace {

TEST(UntunedProcess, AConformalMapLeavesOpenMpAndBlasAsTheyWere) {
  using GetInt = int (*)();
  const auto getThreads = reinterpret_cast<GetInt>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  const int threadsBefore = getThreads != nullptr ? getThreads() : -1;
  const SphericalMapResult map = computeSphericalConformalMap(makeIcosphere(4));
  EXPECT_EQ(map.quality.foldedTriangles, 0);
  if (getThreads != nullptr) {
    EXPECT_EQ(getThreads(), threadsBefore);
  }
  void* gompParallel = dlsym(RTLD_DEFAULT, "GOMP_parallel");
  ASSERT_NE(gompParallel, nullptr);  // CHOLMOD brings libgomp
  Dl_info where{};
  ASSERT_NE(dladdr(gompParallel, &where), 0);
  EXPECT_NE(std::string(where.dli_fname).find("libgomp"), std::string::npos) << where.dli_fname;
  EXPECT_NE(sparseSolverBlasDescription().find("OpenMP as the program set it up"), std::string::npos)
      << sparseSolverBlasDescription();
}

}  // namespace
}  // namespace ms
