morphosphere_core_module(common)
# core/common/version.h is generated from version.h.in with the project's version.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/common/version.h @ONLY)
target_include_directories(ms_core_common PUBLIC ${PROJECT_BINARY_DIR}/generated)
