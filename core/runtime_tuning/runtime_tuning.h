#pragma once
// Process-wide adjustments for MorphoSphere's executables (the CLI, the GUI, the benchmarks and the
// tests that assert them). Linking this library opts in; ms_core_conformal alone changes nothing
// global (docs/developing.md "Runtime tuning"). Link it with morphosphere_runtime_tuning(<target>),
// which keeps the library whole so its definitions take effect without a call.
//
// 1. GOMP_parallel, the entry point GCC compiles `#pragma omp parallel` into, is defined here so
//    that every OpenMP region of CHOLMOD (SuiteSparse 5.12, the only OpenMP user in these
//    processes) runs its body directly on the calling thread. CHOLMOD wraps small loops in regions,
//    several per supernode, with a compiled-in num_threads(4); even on one thread libgomp allocates
//    a team and wakes a barrier for each: about 50,000 regions and a third of the brain.ply
//    factorization (52 -> 35 ms without them). With no team, omp_get_num_threads() is 1 and the
//    loops compute exactly what they compute serially. Where this definition does not take
//    precedence (the core inside a shared library), each CHOLMOD-calling thread gets
//    max-active-levels 0 instead (GCC 12's libgomp keeps it per thread).
// 2. OpenBLAS runs one thread per call (its own pool would make results depend on its thread count
//    and oversubscribe the cores the pipeline fills with one map per core), and its idle pool,
//    which spins in sched_yield for ~0.1 s after load, is shut down: applied when the program
//    starts (a static initializer of this library), and again by applyRuntimeTuning().
#include <string>

namespace ms {

// Applies the OpenBLAS policy now (idempotent).
void applyRuntimeTuning();

// Whether the dynamic linker resolves GOMP_parallel to the inline definition in this process.
bool openMpRegionsRunInline();

}  // namespace ms
