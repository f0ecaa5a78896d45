# viz: VTK-based rendering and VTK-format IO. Links VTK, never Qt Widgets.
# Each subfolder with a CMakeLists.txt is one library ms_viz_<name>.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  IOXML IOLegacy IOImage IOGeometry
  FiltersCore FiltersGeneral FiltersGeometry FiltersSources FiltersModeling
  ImagingCore ImagingGeneral
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  # figures: vector export (GL2PS) and 2D charts
  IOExportGL2PS RenderingGL2PSOpenGL2 ChartsCore ViewsContext2D RenderingContextOpenGL2)

function(morphosphere_viz_module NAME)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  set(target ms_viz_${NAME})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS} ${VTK_LIBRARIES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  morphosphere_warnings(${target})
  # Without autoinit VTK's object factories silently return nothing at run time.
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()

file(GLOB module_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list_file IN LISTS module_lists)
  get_filename_component(module_dir ${list_file} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()
