#pragma once
// CHOLMOD (SuiteSparse 5.12, the only OpenMP user in MorphoSphere's processes) wraps small loops in
// OpenMP parallel regions, several per supernode. Even when they run on one thread, libgomp
// allocates and frees a team and wakes a barrier for each: about 50,000 regions and a third of the
// brain.ply factorization (52 -> 35 ms without them). inline_openmp_regions.cpp therefore defines
// GOMP_parallel, the entry point GCC compiles `#pragma omp parallel` into, so that every program
// linking this module runs each region's body directly on the calling thread: the loops then see
// one thread (omp_get_num_threads() == 1 outside a team) and compute exactly what they compute
// serially. Programs where the definition does not take precedence (for example when the core is
// inside a shared library) keep libgomp's and fall back to max-active-levels 0 (blas_policy.cpp).

namespace ms {

// Whether the dynamic linker resolves GOMP_parallel to the inline definition in this process.
bool openMpRegionsRunInline();

}  // namespace ms
