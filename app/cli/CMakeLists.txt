# morphosphere-cli: a thin client of the core. Each command lives in its own *_command.cpp.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(morphosphere-cli ${cli_sources})
target_include_directories(morphosphere-cli PRIVATE ${PROJECT_SOURCE_DIR})
morphosphere_layer_modules(core core_modules)
morphosphere_layer_modules(viz viz_modules)
target_link_libraries(morphosphere-cli PRIVATE ${core_modules} ${viz_modules} nlohmann_json::nlohmann_json Threads::Threads)
morphosphere_warnings(morphosphere-cli)
