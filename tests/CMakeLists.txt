# One test executable per subfolder; labels name the layer (core, viz, app) and the module.
file(GLOB test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list_file IN LISTS test_lists)
  get_filename_component(test_dir ${list_file} DIRECTORY)
  add_subdirectory(${test_dir})
endforeach()
