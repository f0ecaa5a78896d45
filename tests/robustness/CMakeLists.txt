# Numerical edge cases of the run pipeline: slivers, extreme scales, landmarks sharing a triangle,
# landmarks on one great circle. Each must give correct results or a specific typed error.
morphosphere_test(test_robustness
  SOURCES test_pipeline_edge_cases.cpp
  LIBS ms_core_pipeline ms_core_sample ms_core_correspondence ms_core_conformal ms_core_project ms_core_landmarks
       ms_core_topology ms_core_io ms_core_mesh ms_core_common
  LABELS "core;robustness")
morphosphere_runtime_tuning(test_robustness)
