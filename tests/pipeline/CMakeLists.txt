morphosphere_test(test_pipeline
  SOURCES test_pipeline.cpp test_shape_analysis_stage.cpp test_failure_isolation.cpp test_sample_stages.cpp
  LIBS ms_core_pipeline ms_core_analysis ms_core_sample ms_core_correspondence ms_core_conformal ms_core_project ms_core_landmarks
       ms_core_topology ms_core_io ms_core_mesh ms_core_common
  LABELS "core;pipeline")
morphosphere_test(test_pipeline_realdata
  SOURCES test_pipeline_realdata.cpp
  LIBS ms_core_pipeline ms_core_correspondence ms_core_conformal ms_core_project ms_core_landmarks
       ms_core_topology ms_core_io ms_core_mesh ms_core_common
  LABELS "core;pipeline;realdata")

# morphosphere-cli run on a project with a failing specimen: stdout, report.json, exit code.
morphosphere_test(test_run_cli
  SOURCES test_run_cli.cpp
  LIBS ms_core_sample ms_core_project ms_core_landmarks ms_core_io ms_core_mesh ms_core_common nlohmann_json::nlohmann_json
  LABELS "app;pipeline")
add_dependencies(test_run_cli morphosphere-cli)

# The analysis object (incremental updates) and the conformal-map cache.
morphosphere_test(test_project_analysis
  SOURCES test_project_analysis.cpp test_conformal_map_cache.cpp test_sphere_flow_within_reach.cpp
  LIBS ms_core_pipeline ms_core_analysis ms_core_sample ms_core_correspondence ms_core_conformal ms_core_project
       ms_core_landmarks ms_core_topology ms_core_io ms_core_mesh ms_core_common
  LABELS "core;pipeline")
# Like the programs: CHOLMOD's OpenMP regions inline, OpenBLAS one thread per call (faster maps).
foreach(target test_pipeline test_pipeline_realdata test_project_analysis)
  morphosphere_runtime_tuning(${target})
endforeach()
