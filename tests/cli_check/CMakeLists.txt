# Runs the built morphosphere-cli on files the tests write. The CLI loads its VTK formats module
# (app/cli) at run time, so the tests build it too.
morphosphere_test(test_cli_check
  SOURCES cli_check_test.cpp cli_vtk_formats_test.cpp
  LIBS ms_core_mesh nlohmann_json::nlohmann_json
  LABELS "app;cli_check")
target_compile_definitions(test_cli_check PRIVATE
  MORPHOSPHERE_CLI_FILE="$<TARGET_FILE:morphosphere-cli>"
  MORPHOSPHERE_VTK_FORMATS_MODULE_FILE="$<TARGET_FILE:morphosphere-vtk-formats>")
add_dependencies(test_cli_check morphosphere-cli morphosphere-vtk-formats)

morphosphere_test(test_cli_check_realdata
  SOURCES cli_check_realdata_test.cpp
  LIBS ms_core_mesh nlohmann_json::nlohmann_json
  LABELS "app;cli_check;realdata")
add_dependencies(test_cli_check_realdata morphosphere-cli morphosphere-vtk-formats)
