# The views of issue 12: geometry without a display, rendering under xvfb-run (label render).
morphosphere_test(test_views_geometry SOURCES test_views_geometry.cpp LIBS ms_viz_views LABELS "viz;views")
