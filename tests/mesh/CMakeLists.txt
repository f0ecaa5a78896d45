morphosphere_test(test_mesh
  SOURCES icosphere_test.cpp closest_point_on_triangle_test.cpp triangle_bvh_test.cpp sphere_folds_test.cpp
          vertex_clustering_test.cpp
  LIBS ms_core_mesh
  LABELS "core;mesh")
