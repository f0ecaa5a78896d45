# Offscreen rendering needs an X display: run under xvfb-run (see docs). Without one the tests
# skip, or fail when MORPHOSPHERE_REQUIRE_DISPLAY=1.
morphosphere_test(test_render SOURCES test_render.cpp LIBS ms_viz_render ms_core_mesh LABELS "viz;render")

morphosphere_test(test_scene_layers SOURCES test_scene_layers.cpp test_scene_camera.cpp LIBS ms_viz_render ms_core_mesh ms_core_landmarks LABELS "viz;render")
morphosphere_test(test_figure_export SOURCES test_figure_export.cpp LIBS ms_viz_render ms_core_mesh LABELS "viz;render")
morphosphere_test(test_chart_view SOURCES test_chart_view.cpp LIBS ms_viz_render LABELS "viz;render")
morphosphere_test(test_gpu_shaders SOURCES test_gpu_shaders.cpp LIBS ms_viz_render ms_core_mesh LABELS "viz;render")
