#pragma once
// How the sparse solvers call the system BLAS (whatever libblas.so.3 Debian's alternatives select).
// OpenBLAS is set to one thread per call: its own pool would make results depend on its thread
// count and oversubscribe the cores that the pipeline already fills with one map per core. Its
// sequential build is not safe to call from two threads at once, so calls are then serialized.
#include <mutex>
#include <optional>
#include <string>

namespace ms {

// Applies the policy (once per process) and describes the BLAS, e.g. for the map report.
const std::string& sparseSolverBlasDescription();

// Applies the policy now. The first solve would do it anyway; programs call this first thing in
// main so OpenBLAS's unused thread pool stops spinning before the input is even read.
inline void applyBlasPolicy() { sparseSolverBlasDescription(); }

// Call around every CHOLMOD or BLAS call, holding the returned lock (if any) for its duration: it
// keeps the calling thread's OpenMP regions serial and serializes calls to a sequential OpenBLAS.
std::optional<std::unique_lock<std::mutex>> prepareBlasCall();

}  // namespace ms
