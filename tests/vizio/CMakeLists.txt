morphosphere_test(test_vizio
  SOURCES mesh_loader_test.cpp
  LIBS ms_viz_io
  LABELS "viz;io")
