# The annotation's Qt-free part: landmark points with state and the placement interaction model.
add_library(ms_gui_annotation STATIC landmark_points.cpp landmark_interaction.cpp landmark_proposal.cpp)
target_include_directories(ms_gui_annotation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_gui_annotation PUBLIC ms_core_landmarks ms_core_mesh ms_core_common)
target_compile_features(ms_gui_annotation PUBLIC cxx_std_17)
morphosphere_warnings(ms_gui_annotation)
