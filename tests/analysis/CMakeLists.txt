morphosphere_test(test_analysis
  SOURCES test_unit_volume.cpp test_procrustes.cpp test_pca.cpp test_thin_plate_spline.cpp test_closest_point.cpp
          test_surface_comparison.cpp test_shape_analysis.cpp test_shape_analysis_outputs.cpp
  LIBS ms_core_analysis ms_core_mesh ms_core_io ms_core_common
  LABELS "core;analysis")
