morphosphere_test(test_prepare SOURCES test_prepare.cpp
  LIBS ms_core_prepare ms_core_topology ms_core_mesh
  LABELS "core;prepare")
morphosphere_test(test_prepare_realdata SOURCES test_prepare_realdata.cpp
  LIBS ms_core_prepare ms_core_topology ms_core_io ms_core_mesh
  LABELS "core;prepare;realdata")
