morphosphere_test(test_sample
  SOURCES sample_project_test.cpp
  LIBS ms_core_sample ms_core_topology
  LABELS "core;sample")
