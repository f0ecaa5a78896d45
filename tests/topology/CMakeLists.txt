morphosphere_test(test_topology
  SOURCES topology_check_test.cpp mesh_repair_test.cpp self_intersections_test.cpp bad_input_corpus_test.cpp
          mesh_edges_test.cpp
  LIBS ms_core_topology ms_core_io
  LABELS "core;topology")

# The 100 finch skull STLs of ../shared/data (skips when absent).
morphosphere_test(test_topology_realdata
  SOURCES finch_skulls_test.cpp
  LIBS ms_core_topology ms_core_io
  LABELS "core;topology;realdata")
