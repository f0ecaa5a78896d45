morphosphere_test(test_conformal
  SOURCES test_spherical_conformal_map.cpp test_mobius_centring.cpp test_sparse_spd_solver.cpp test_fold_untangling.cpp
  LIBS ms_core_conformal ms_core_mesh
  LABELS "core;conformal")
morphosphere_test(test_conformal_realdata
  SOURCES test_conformal_realdata.cpp
  LIBS ms_core_conformal ms_core_io ms_core_mesh
  LABELS "core;conformal;realdata")
