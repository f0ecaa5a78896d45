# Fuzzing of every file reader: the mesh readers (PLY, OBJ, STL, OFF), the landmark readers and the
# project reader. The reader dispatch and its contract live in fuzz_readers.h, shared by
#  - test_fuzz_replay (normal build, any compiler): replays corpus/<target>/ and crashers/<target>/;
#  - the libFuzzer targets fuzz_<name> (clang only, -DMORPHOSPHERE_FUZZ=ON):
#   cmake -G Ninja -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DMORPHOSPHERE_FUZZ=ON -DMORPHOSPHERE_BUILD_GUI=OFF -DMORPHOSPHERE_BUILD_BENCHMARKS=OFF
#   ninja -C build-fuzz fuzz_ply && cp -r tests/fuzz/corpus/fuzz_ply /tmp/c && \
#     build-fuzz/bin/fuzz_ply -max_total_time=660 -rss_limit_mb=2048 -timeout=10 /tmp/c
# A crash goes to crashers/<target>/ once fixed (see crashers/README.md). A grown corpus goes back with
#   fuzz_<name> -merge=1 tests/fuzz/corpus/<target> <grown corpus>
# which adds only the inputs that bring new coverage (keep each folder under ~300 KB).
morphosphere_test(test_fuzz_replay
  SOURCES replay_test.cpp
  LIBS ms_core_io ms_core_landmarks ms_core_project
  LABELS "core;fuzz")
target_include_directories(test_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR})

if(NOT MORPHOSPHERE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MORPHOSPHERE_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# The readers' own modules are instrumented by morphosphere_fuzzed_module (top-level CMakeLists.txt).
# target name -> ms::fuzz::Reader enumerator (the list in fuzz_readers.h)
set(fuzz_targets
  fuzz_ply:Ply fuzz_obj:Obj fuzz_stl:Stl fuzz_off:Off
  fuzz_landmarks_csv:LandmarksCsv fuzz_landmarks_mrk_json:LandmarksMrkJson fuzz_landmarks_fcsv:LandmarksFcsv
  fuzz_landmarks_pts:LandmarksPts fuzz_landmarks_nts:LandmarksNts fuzz_landmarks_stv:LandmarksStv
  fuzz_project:Project)
foreach(pair ${fuzz_targets})
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 target)
  list(GET pair 1 reader)
  add_executable(${target} fuzz_target.cpp)
  target_compile_definitions(${target} PRIVATE MS_FUZZ_READER=${reader})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ms_core_io ms_core_landmarks ms_core_project)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  morphosphere_warnings(${target})
endforeach()
