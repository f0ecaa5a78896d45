morphosphere_test(test_mesh
  SOURCES icosphere_test.cpp
  LIBS ms_core_mesh
  LABELS "core;mesh")
