morphosphere_test(test_volume SOURCES test_volume.cpp
  LIBS ms_viz_volume ms_core_prepare ms_core_topology ms_core_mesh
  LABELS "viz;volume")

# The volume benchmark needs VTK, so it lives here rather than in tests/bench (core only).
if(MORPHOSPHERE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_volume_prepare bench_volume_prepare.cpp)
  target_link_libraries(bench_volume_prepare PRIVATE ms_viz_volume ms_core_prepare benchmark::benchmark)
  morphosphere_warnings(bench_volume_prepare)
endif()
