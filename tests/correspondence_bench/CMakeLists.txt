# The correspondence benchmark with known truth (docs/correspondence.md "Correspondence benchmark"):
# a population generator and the measurement of `run` against a landmark thin-plate spline, as a
# library (the kernel and refinement work measures itself with it), a program that prints the
# table, and a test of the harness.
add_library(ms_test_correspondence_bench STATIC correspondence_population.cpp correspondence_measure.cpp)
target_include_directories(ms_test_correspondence_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_test_correspondence_bench PUBLIC
  ms_core_pipeline ms_core_prepare ms_core_analysis ms_core_sample ms_core_correspondence ms_core_conformal ms_core_project
  ms_core_landmarks ms_core_topology ms_core_io ms_core_mesh ms_core_common)
morphosphere_warnings(ms_test_correspondence_bench)

# build/bin/correspondence-benchmark: prints (and with --write-doc, writes) the table.
add_executable(correspondence-benchmark correspondence_benchmark_main.cpp)
target_link_libraries(correspondence-benchmark PRIVATE ms_test_correspondence_bench)
target_compile_definitions(correspondence-benchmark PRIVATE MORPHOSPHERE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
morphosphere_warnings(correspondence-benchmark)
morphosphere_runtime_tuning(correspondence-benchmark)

morphosphere_test(test_correspondence_bench
  SOURCES test_correspondence_bench.cpp
  LIBS ms_test_correspondence_bench ms_core_topology
  LABELS "core;correspondence;realdata")
morphosphere_runtime_tuning(test_correspondence_bench)
