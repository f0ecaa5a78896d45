cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config looks for MPI::MPI_C (see docs/building.md).
project(MorphoSphere VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(MORPHOSPHERE_BUILD_GUI "Build the Qt 6 GUI" ON)
option(MORPHOSPHERE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MORPHOSPHERE_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(MORPHOSPHERE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(MORPHOSPHERE_WERROR "Treat warnings in the project's own targets as errors" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# SuiteSparse 5.12 on Debian ships no CMake config: find CHOLMOD directly.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(morphosphere_cholmod INTERFACE)
target_include_directories(morphosphere_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(morphosphere_cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} ${CMAKE_DL_LIBS})

# Warnings for the project's own targets only (third-party headers come in as SYSTEM).
function(morphosphere_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wno-missing-field-initializers)
  if(MORPHOSPHERE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A core module: every .cpp in the calling folder becomes the static library ms_core_<NAME>.
# Modules include each other as "core/<module>/<file>.h" from the source root.
function(morphosphere_core_module NAME)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  set(target ms_core_${NAME})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC Eigen3::Eigen ${ARG_DEPENDS})
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  morphosphere_warnings(${target})
endfunction()

# Modules whose readers the libFuzzer targets (tests/fuzz) exercise: with MORPHOSPHERE_FUZZ, coverage
# feedback and sanitizers inside the readers themselves.
function(morphosphere_fuzzed_module target)
  if(MORPHOSPHERE_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(${target} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

# Opts an executable into the process-wide OpenMP/BLAS adjustments (core/runtime_tuning): the whole
# library is linked so that its GOMP_parallel definition and start-up policy take effect.
function(morphosphere_runtime_tuning target)
  target_link_libraries(${target} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ms_core_runtime_tuning>")
endfunction()

# A GoogleTest executable registered with ctest, one ctest entry per test case.
function(morphosphere_test NAME)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${NAME} PRIVATE
    MORPHOSPHERE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MORPHOSPHERE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  morphosphere_warnings(${NAME})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  gtest_discover_tests(${NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
  # A label list does not survive gtest_discover_tests' PROPERTIES (the ';' splits it), so the
  # labels are set by a file ctest includes after the discovered tests exist.
  set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${NAME}_labels.cmake)
  file(WRITE ${label_file} "if(${NAME}_TESTS)\n  set_tests_properties(\${${NAME}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
endfunction()

# The library targets of every module folder of a layer, e.g. ms_core_io, ms_core_mesh, ...
function(morphosphere_layer_modules LAYER OUT_VAR)
  file(GLOB module_lists ${PROJECT_SOURCE_DIR}/${LAYER}/*/CMakeLists.txt)
  set(modules)
  foreach(list_file IN LISTS module_lists)
    get_filename_component(module_dir ${list_file} DIRECTORY)
    get_filename_component(module ${module_dir} NAME)
    # Opt-in only, through morphosphere_runtime_tuning(<target>).
    if(LAYER STREQUAL "core" AND module STREQUAL "runtime_tuning")
      continue()
    endif()
    list(APPEND modules ms_${LAYER}_${module})
  endforeach()
  set(${OUT_VAR} ${modules} PARENT_SCOPE)
endfunction()

add_subdirectory(core)
add_subdirectory(viz)
add_subdirectory(app)
add_subdirectory(packaging)

if(MORPHOSPHERE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
