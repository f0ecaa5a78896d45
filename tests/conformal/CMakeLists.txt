morphosphere_test(test_conformal
  SOURCES test_spherical_conformal_map.cpp test_mobius_centring.cpp test_sparse_spd_solver.cpp test_fold_untangling.cpp
          test_fold_free_map.cpp test_convex_embedding.cpp test_angle_polish.cpp
  LIBS ms_core_conformal ms_core_mesh
  LABELS "core;conformal")
# The measured OpenMP/BLAS adjustments are asserted here (InlineOpenMpRegions), so it opts in like the programs.
morphosphere_runtime_tuning(test_conformal)
# ...and without them, linking the conformal module changes nothing process-wide.
morphosphere_test(test_conformal_untuned
  SOURCES test_untuned_process.cpp
  LIBS ms_core_conformal ms_core_mesh ${CMAKE_DL_LIBS}
  LABELS "core;conformal")
morphosphere_test(test_conformal_realdata
  SOURCES test_conformal_realdata.cpp
  LIBS ms_core_conformal ms_core_io ms_core_mesh
  LABELS "core;conformal;realdata")
morphosphere_runtime_tuning(test_conformal_realdata)
