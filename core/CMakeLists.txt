# core: geometry and morphometrics. No Qt, no VTK (tests/layering enforces it).
# Each subfolder with a CMakeLists.txt is one module library ms_core_<name>.
file(GLOB module_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list_file IN LISTS module_lists)
  get_filename_component(module_dir ${list_file} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()
