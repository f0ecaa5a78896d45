morphosphere_test(test_project
  SOURCES project_test.cpp project_refusal_test.cpp
  LIBS ms_core_project
  LABELS "core;project")
