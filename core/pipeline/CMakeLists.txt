morphosphere_core_module(pipeline DEPENDS ms_core_analysis ms_core_correspondence ms_core_conformal ms_core_project ms_core_landmarks
  ms_core_topology ms_core_io ms_core_mesh ms_core_common nlohmann_json::nlohmann_json Threads::Threads)
# The conformal-map cache keys its entries by the program's version (conformal_map_cache.cpp).
target_compile_definitions(ms_core_pipeline PRIVATE MORPHOSPHERE_VERSION="${PROJECT_VERSION}")
