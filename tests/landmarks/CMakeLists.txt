morphosphere_test(test_landmarks
  SOURCES closest_point_test.cpp landmark_io_test.cpp landmark_template_test.cpp
  LIBS ms_core_landmarks
  LABELS "core;landmarks")
target_include_directories(test_landmarks PRIVATE ${PROJECT_SOURCE_DIR})
