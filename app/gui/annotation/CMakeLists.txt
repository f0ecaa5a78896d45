# The annotation's Qt-free part: landmark points with state, the placement interaction model and
# the proposals (by alignment; through a finished run's consistent parameterization).
add_library(ms_gui_annotation STATIC landmark_points.cpp landmark_interaction.cpp landmark_proposal.cpp analysis_proposal.cpp)
target_include_directories(ms_gui_annotation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_gui_annotation PUBLIC ms_core_pipeline ms_core_landmarks ms_core_mesh ms_core_common)
target_compile_features(ms_gui_annotation PUBLIC cxx_std_17)
morphosphere_warnings(ms_gui_annotation)
