# The views of issue 12: geometry without a display; rendering under xvfb-run (label render: the
# rendered tests skip without a display, or fail when MORPHOSPHERE_REQUIRE_DISPLAY=1).
morphosphere_test(test_views_geometry SOURCES test_views_geometry.cpp LIBS ms_viz_views LABELS "viz;views")
morphosphere_test(test_views_render SOURCES test_views_render.cpp LIBS ms_viz_views ms_core_analysis LABELS "viz;views;render")
# The render tests run the CLI (sample + run make their results folder; render's bad-input cases).
add_dependencies(test_views_render morphosphere-cli)
# The morph video is decoded back with libtheoradec + libogg (what VTK's Ogg Theora writer builds on).
find_path(THEORA_INCLUDE_DIR theora/theoradec.h)
find_library(THEORADEC_LIBRARY theoradec)
find_library(OGG_LIBRARY ogg)
if(THEORA_INCLUDE_DIR AND THEORADEC_LIBRARY AND OGG_LIBRARY)
  target_include_directories(test_views_render SYSTEM PRIVATE ${THEORA_INCLUDE_DIR})
  target_link_libraries(test_views_render PRIVATE ${THEORADEC_LIBRARY} ${OGG_LIBRARY})
  target_compile_definitions(test_views_render PRIVATE MORPHOSPHERE_HAVE_THEORA_DECODER=1)
endif()
