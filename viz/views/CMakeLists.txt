# The views of issue 12 (grid, texture, LOD wireframe, displacement and growth maps, morphs, sphere
# view, PCA scatter) on top of SceneView's layers, and renderFigure(), shared by the CLI and the GUI.
morphosphere_viz_module(views DEPENDS ms_viz_render ms_core_results ms_core_analysis ms_core_landmarks ms_core_mesh ms_core_io)

# Writes resources/textures/{checkerboard,graticule}.png from the generators above.
add_executable(morphosphere-texture-generator tools/texture_generator.cpp)
target_link_libraries(morphosphere-texture-generator PRIVATE ms_viz_views)
morphosphere_warnings(morphosphere-texture-generator)
