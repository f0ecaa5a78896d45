# morphosphere-cli: a thin client of the core. Each command lives in its own *_command.cpp.
# It links no VTK: the VTK-backed formats (.vtp, .vtk, volumes) are in the module
# morphosphere-vtk-formats, which the CLI dlopen()s from <bin>/../lib only when it reads such a file
# (vtk_formats.h), so that every other command starts without loading VTK.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

add_library(morphosphere-vtk-formats MODULE vtk_formats_module/vtk_formats_module.cpp)
target_include_directories(morphosphere-vtk-formats PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(morphosphere-vtk-formats PRIVATE ms_viz_io ms_viz_volume)
# Only the entry point is exported; the static libraries inside (core, viz) stay private to the module.
set_target_properties(morphosphere-vtk-formats PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
target_link_options(morphosphere-vtk-formats PRIVATE -Wl,--exclude-libs,ALL)
morphosphere_warnings(morphosphere-vtk-formats)

add_executable(morphosphere-cli ${cli_sources})
target_include_directories(morphosphere-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(morphosphere-cli PRIVATE
  MORPHOSPHERE_VTK_FORMATS_MODULE_NAME="$<TARGET_FILE_NAME:morphosphere-vtk-formats>")
morphosphere_layer_modules(core core_modules)
target_link_libraries(morphosphere-cli PRIVATE ${core_modules} ms_viz_volume_types nlohmann_json::nlohmann_json
  Threads::Threads ${CMAKE_DL_LIBS})
# Building the CLI builds the module it loads.
add_dependencies(morphosphere-cli morphosphere-vtk-formats)
morphosphere_warnings(morphosphere-cli)
morphosphere_runtime_tuning(morphosphere-cli)
