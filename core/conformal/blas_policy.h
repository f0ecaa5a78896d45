#pragma once
// How the sparse solvers call the system BLAS (whatever libblas.so.3 Debian's alternatives select).
// This module sets nothing process-wide: MorphoSphere's executables link ms_core_runtime_tuning,
// which sets OpenBLAS to one thread per call and runs CHOLMOD's OpenMP regions inline
// (core/runtime_tuning/runtime_tuning.h). OpenBLAS's sequential build is not safe to call from two
// threads at once, so calls are then serialized here.
#include <mutex>
#include <optional>
#include <string>

namespace ms {

// Describes the BLAS and the OpenMP handling in effect, e.g. for the map report's "blas" field.
const std::string& sparseSolverBlasDescription();

// Call around every CHOLMOD or BLAS call, holding the returned lock (if any) for its duration: it
// serializes calls to a sequential OpenBLAS and, with the runtime tuning linked, keeps the calling
// thread's OpenMP regions serial where they cannot run inline.
std::optional<std::unique_lock<std::mutex>> prepareBlasCall();

}  // namespace ms
