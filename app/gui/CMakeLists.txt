# morphosphere: the Qt 6 desktop app, a thin shell over the core and the viz facade (no VTK headers here).
# ms_gui holds everything but main() so that the GUI tests drive the very same window.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent)
# Only for autoinit: the executable links VTK rendering through ms_viz_render.
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation)

add_subdirectory(annotation)

file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM gui_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(ms_gui STATIC ${gui_sources})
# moc needs no library built first: let it run (and the objects compile) while the dependencies build.
set_target_properties(ms_gui PROPERTIES AUTOMOC ON AUTOGEN_ORIGIN_DEPENDS OFF)
target_include_directories(ms_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_gui PUBLIC
  ms_gui_annotation ms_viz_render ms_viz_io
  ms_core_project ms_core_prepare ms_core_landmarks ms_core_topology ms_core_io ms_core_mesh ms_core_common
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Concurrent Threads::Threads)
morphosphere_warnings(ms_gui)

# morphosphere.qrc: the window icon, built into the program (Qt resource system).
add_executable(morphosphere main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/morphosphere.qrc)
set_target_properties(morphosphere PROPERTIES AUTORCC ON)
target_link_libraries(morphosphere PRIVATE ms_gui)
morphosphere_warnings(morphosphere)
morphosphere_runtime_tuning(morphosphere)
vtk_module_autoinit(TARGETS morphosphere MODULES ${VTK_LIBRARIES})
