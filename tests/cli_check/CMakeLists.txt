# Runs the built morphosphere-cli on files the tests write.
morphosphere_test(test_cli_check
  SOURCES cli_check_test.cpp
  LIBS ms_core_mesh nlohmann_json::nlohmann_json
  LABELS "app;cli_check")
add_dependencies(test_cli_check morphosphere-cli)

morphosphere_test(test_cli_check_realdata
  SOURCES cli_check_realdata_test.cpp
  LIBS ms_core_mesh nlohmann_json::nlohmann_json
  LABELS "app;cli_check;realdata")
add_dependencies(test_cli_check_realdata morphosphere-cli)
