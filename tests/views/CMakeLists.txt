# The views of issue 12: geometry without a display; rendering under xvfb-run (label render: the
# rendered tests skip without a display, or fail when MORPHOSPHERE_REQUIRE_DISPLAY=1).
morphosphere_test(test_views_geometry SOURCES test_views_geometry.cpp LIBS ms_viz_views LABELS "viz;views")
morphosphere_test(test_views_render SOURCES test_views_render.cpp LIBS ms_viz_views ms_core_analysis LABELS "viz;views;render")
# The render tests run the CLI (sample + run make their results folder; render's bad-input cases).
add_dependencies(test_views_render morphosphere-cli)
