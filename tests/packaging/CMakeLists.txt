# The version in one place and the shipped resources (resources/, packaging/): see test_packaging.cpp.
morphosphere_test(test_packaging
  SOURCES test_packaging.cpp colormap_tables.cpp
  LIBS ms_core_sample ms_viz_render ms_core_mesh ms_core_common nlohmann_json::nlohmann_json
  LABELS "app;packaging")
target_compile_definitions(test_packaging PRIVATE MORPHOSPHERE_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(test_packaging morphosphere-cli morphosphere-vtk-formats)
if(TARGET morphosphere)
  # Labelled gui: Qt's global caches are not freed at exit, so under ASan it runs with the GUI tests
  # (preset asan-display, no leak checks).
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Widgets)
  morphosphere_test(test_desktop_integration
    SOURCES test_desktop_integration.cpp ${PROJECT_SOURCE_DIR}/app/gui/about_dialog.cpp
    LIBS ms_core_sample ms_core_mesh ms_core_common Qt6::Core Qt6::Widgets
    LABELS "app;gui;packaging")
  target_compile_definitions(test_desktop_integration PRIVATE MORPHOSPHERE_PROJECT_VERSION="${PROJECT_VERSION}"
    MORPHOSPHERE_GUI_EXECUTABLE="$<TARGET_FILE:morphosphere>")
  add_dependencies(test_desktop_integration morphosphere)
endif()

# The desktop entry, the AppStream metainfo and the MIME XML against the freedesktop validators.
add_test(NAME packaging.resources_validate
  COMMAND ${PROJECT_SOURCE_DIR}/packaging/check-resources ${PROJECT_BINARY_DIR}/packaging)
set_tests_properties(packaging.resources_validate PROPERTIES LABELS "app;packaging" SKIP_RETURN_CODE 77)

# cmake --install into a temporary prefix: the desktop files in place, the installed CLI finds its module.
add_test(NAME packaging.install_tree COMMAND ${PROJECT_SOURCE_DIR}/packaging/check-install ${PROJECT_BINARY_DIR})
set_tests_properties(packaging.install_tree PROPERTIES LABELS "app;packaging")
