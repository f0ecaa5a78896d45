# morphosphere: the Qt 6 desktop app, a thin shell over the core and the viz facade (no VTK headers here).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent)
# Only for autoinit: the executable links VTK rendering through ms_viz_render.
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation)

file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# morphosphere.qrc: the window icon, built into the program (Qt resource system).
add_executable(morphosphere ${gui_sources} ${CMAKE_CURRENT_SOURCE_DIR}/morphosphere.qrc)
set_target_properties(morphosphere PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(morphosphere PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(morphosphere PRIVATE
  ms_viz_render ms_viz_io
  ms_core_project ms_core_prepare ms_core_landmarks ms_core_topology ms_core_io ms_core_mesh ms_core_common
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Concurrent Threads::Threads)
morphosphere_warnings(morphosphere)
morphosphere_runtime_tuning(morphosphere)
vtk_module_autoinit(TARGETS morphosphere MODULES ${VTK_LIBRARIES})
