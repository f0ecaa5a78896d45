# libFuzzer targets for the mesh readers (clang only). Nothing happens unless MORPHOSPHERE_FUZZ is ON:
#   cmake -G Ninja -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DMORPHOSPHERE_FUZZ=ON -DMORPHOSPHERE_BUILD_GUI=OFF -DMORPHOSPHERE_BUILD_BENCHMARKS=OFF
#   ninja -C build-fuzz fuzz_ply && build-fuzz/bin/fuzz_ply -jobs=1 -max_total_time=180 <corpus copy>
if(NOT MORPHOSPHERE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MORPHOSPHERE_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(format ply obj stl off)
  set(target fuzz_${format})
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ms_core_io)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  morphosphere_warnings(${target})
endforeach()
