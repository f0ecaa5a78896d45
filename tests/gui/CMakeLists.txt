# Runs the `morphosphere` GUI itself (--screenshot) and tests its specimen list; exists only when
# the GUI is built.
if(TARGET ms_gui_annotation)
  # The Qt-free landmark placement model: no display.
  morphosphere_test(test_landmark_interaction
    SOURCES test_landmark_interaction.cpp test_landmark_proposal.cpp
    LIBS ms_gui_annotation ms_core_sample ms_core_project ms_core_io ms_core_conformal ms_core_correspondence
    LABELS "app;gui")
endif()
if(NOT TARGET morphosphere)
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Concurrent)
morphosphere_test(test_gui
  SOURCES test_gui.cpp test_specimen_list.cpp test_task_runner.cpp test_project_document.cpp
  LIBS ms_gui
  LABELS "app;gui")
set_target_properties(test_gui PROPERTIES AUTOMOC ON)
target_compile_definitions(test_gui PRIVATE MORPHOSPHERE_GUI_EXECUTABLE="$<TARGET_FILE:morphosphere>")
add_dependencies(test_gui morphosphere)

# The real main window driven in-process (and as a child process killed mid-edit).
morphosphere_test(test_annotation_window
  SOURCES test_annotation_window.cpp test_annotation_view.cpp
  LIBS ms_gui ms_core_sample
  LABELS "app;gui")

# After the discovered tests are defined at ctest time: the tests that map real windows on the
# shared X screen, where a second window would cover the first (no window manager), run one at a
# time (one lock for every such test of every GUI test program).
function(morphosphere_lock_x_screen test_program name_regex)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${test_program}_x_screen.cmake "
if(${test_program}_TESTS)
  foreach(name IN LISTS ${test_program}_TESTS)
    if(name MATCHES \"${name_regex}\")
      set_tests_properties(\${name} PROPERTIES RESOURCE_LOCK morphosphere_x_screen)
    endif()
  endforeach()
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${test_program}_x_screen.cmake)
endfunction()
morphosphere_lock_x_screen(test_gui "^GuiScreenshot[.]")
morphosphere_lock_x_screen(test_annotation_window "^AnnotationWindow[.]")

# The analysis and results half, driven in process (QTest) on the real widgets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
find_library(XCB_LIBRARY xcb REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation)
morphosphere_test(test_gui_results
  SOURCES test_results_window.cpp test_results_export.cpp
  LIBS ms_gui ms_core_sample Qt6::Test ${XCB_LIBRARY}
  LABELS "app;gui")
set_target_properties(test_gui_results PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS test_gui_results MODULES ${VTK_LIBRARIES})
morphosphere_lock_x_screen(test_gui_results "^ResultsGui[.]")
