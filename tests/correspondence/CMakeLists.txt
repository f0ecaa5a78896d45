morphosphere_test(test_correspondence
  SOURCES test_sphere_lddmm.cpp test_landmark_hamiltonian.cpp test_spherical_procrustes.cpp test_sphere_resampling.cpp test_kernel_selection.cpp test_groupwise_refinement.cpp
  LIBS ms_core_correspondence ms_core_mesh ms_core_common
  LABELS "core;correspondence")
