morphosphere_viz_module(render DEPENDS ms_core_mesh ms_core_topology ms_core_landmarks ms_core_common)
# renderingUnavailableReason() asks the X server directly before VTK would abort on a missing display.
find_package(X11 REQUIRED)
target_link_libraries(ms_viz_render PRIVATE X11::X11)
