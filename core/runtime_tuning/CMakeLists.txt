# Opt-in process-wide adjustments (GOMP_parallel defined inline, OpenBLAS one thread per call):
# only MorphoSphere's own executables link this, through morphosphere_runtime_tuning(<target>), so a
# program that links ms_core_conformal alone keeps its OpenMP and BLAS as they are.
morphosphere_core_module(runtime_tuning DEPENDS ${CMAKE_DL_LIBS})
