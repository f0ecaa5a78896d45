add_test(NAME layering.core_has_no_qt_or_vtk_and_viz_has_no_qt_widgets
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering.core_has_no_qt_or_vtk_and_viz_has_no_qt_widgets PROPERTIES LABELS "layering")
# The check itself must catch a violation: run it on a planted bad tree.
add_test(NAME layering.detects_a_planted_violation
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/planted -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering.detects_a_planted_violation PROPERTIES LABELS "layering" WILL_FAIL TRUE)

# No external symbol may be defined by two module libraries (silent one-definition-rule breaks).
morphosphere_layer_modules(core core_modules)
morphosphere_layer_modules(viz viz_modules)
set(module_archives)
foreach(module IN LISTS core_modules viz_modules)
  list(APPEND module_archives $<TARGET_FILE:${module}>)
endforeach()
add_test(NAME layering.no_symbol_defined_in_two_module_libraries
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_duplicate_symbols.sh ${module_archives})
set_tests_properties(layering.no_symbol_defined_in_two_module_libraries PROPERTIES LABELS "layering")
