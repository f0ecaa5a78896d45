# Google Benchmark targets: every bench_<name>.cpp here becomes build/bin/bench_<name>.
# They are not ctest tests: speed is measured by running them, never asserted.
if(NOT MORPHOSPHERE_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
morphosphere_layer_modules(core core_modules)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${core_modules} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE MORPHOSPHERE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  morphosphere_warnings(${name})
  morphosphere_runtime_tuning(${name})
endforeach()
# The rendering benchmark needs the viz engine (VTK); the others stay core-only.
target_link_libraries(bench_render PRIVATE ms_viz_render)
