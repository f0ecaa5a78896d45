# ms_viz_volume_types: the VTK-free part of volume import (formats, their detection by path, the
# option and result structs of volume preparation). Not a module of its own (viz/*/CMakeLists.txt
# are the modules): ms_viz_volume builds on it, and morphosphere-cli links it to detect volumes
# without loading VTK (the reading itself is in the VTK formats module, app/cli/vtk_formats.h).
add_library(ms_viz_volume_types STATIC volume_types.cpp)
target_include_directories(ms_viz_volume_types PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_viz_volume_types PUBLIC ms_core_prepare ms_core_mesh)
target_compile_features(ms_viz_volume_types PUBLIC cxx_std_17)
set_target_properties(ms_viz_volume_types PROPERTIES POSITION_INDEPENDENT_CODE ON)
morphosphere_warnings(ms_viz_volume_types)
