morphosphere_test(test_common
  SOURCES background_task_test.cpp
  LIBS ms_core_common
  LABELS "core;common")
