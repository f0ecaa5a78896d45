morphosphere_test(test_io
  SOURCES ply_read_test.cpp ply_write_test.cpp obj_stl_off_test.cpp malformed_test.cpp assimp_files_test.cpp robustness_test.cpp
          allocation_probe.cpp
  LIBS ms_core_io
  LABELS "core;io")
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR})
