# Install rules and the Debian package (cmake --install build; cd build && cpack -G DEB).
# One component, "runtime": the two programs, the VTK formats module the CLI dlopen()s, the desktop
# integration files and the data under share/morphosphere. There are no public headers or libraries
# (the core and viz libraries are static and internal), so there is no development component.
include(GNUInstallDirs)

set(resources ${PROJECT_SOURCE_DIR}/resources)
set(app_id org.morphosphere.MorphoSphere)

# The CLI finds its module at <bin>/../lib/<module> (app/cli/vtk_formats.cpp), so these two folders
# are fixed rather than GNUInstallDirs' multiarch lib/x86_64-linux-gnu. Both link only system
# libraries, so no RPATH is needed (CMake drops the build-tree RPATH on install).
install(TARGETS morphosphere-cli RUNTIME DESTINATION bin COMPONENT runtime)
if(TARGET morphosphere)
  install(TARGETS morphosphere RUNTIME DESTINATION bin COMPONENT runtime)
endif()
# Every run-time loaded module of the programs (MODULE libraries named morphosphere-*, e.g. the VTK
# formats module, and any module a later command adds the same way) goes to lib/ beside bin/.
function(morphosphere_collect_modules dir out_var)
  set(found ${${out_var}})
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "MODULE_LIBRARY" AND target MATCHES "^morphosphere-")
      list(APPEND found ${target})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    morphosphere_collect_modules(${subdir} found)
  endforeach()
  set(${out_var} ${found} PARENT_SCOPE)
endfunction()
set(runtime_modules)
morphosphere_collect_modules(${PROJECT_SOURCE_DIR} runtime_modules)
if(NOT "morphosphere-vtk-formats" IN_LIST runtime_modules)
  message(FATAL_ERROR "packaging: the CLI's module morphosphere-vtk-formats was not found among the targets")
endif()
install(TARGETS ${runtime_modules} LIBRARY DESTINATION lib COMPONENT runtime)

# Desktop integration (freedesktop.org locations; Debian's triggers refresh the caches).
install(FILES ${resources}/desktop/${app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES ${resources}/desktop/morphosphere.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages COMPONENT runtime)
configure_file(${resources}/desktop/${app_id}.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/${app_id}.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${app_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)
install(FILES ${resources}/icons/morphosphere.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)
foreach(size IN ITEMS 16 22 24 32 48 64 128 256 512)
  install(FILES ${resources}/icons/hicolor/${size}x${size}/morphosphere.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps COMPONENT runtime)
endforeach()

# Data: colour maps, landmark templates and (from the visualization work) the grid's textures.
install(DIRECTORY ${resources}/colormaps ${resources}/templates DESTINATION ${CMAKE_INSTALL_DATADIR}/morphosphere COMPONENT runtime)
if(EXISTS ${resources}/textures)
  install(DIRECTORY ${resources}/textures DESTINATION ${CMAKE_INSTALL_DATADIR}/morphosphere COMPONENT runtime)
endif()

# Documentation; Debian wants the licence as /usr/share/doc/<package>/copyright.
set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/morphosphere)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/debian-copyright DESTINATION ${doc_dir} RENAME copyright COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CITATION.cff ${PROJECT_SOURCE_DIR}/docs/third-party-licenses.md
        DESTINATION ${doc_dir} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${doc_dir}/docs COMPONENT runtime
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg" PATTERN "third-party-licenses.md" EXCLUDE)

# CPack: cpack -G DEB in the build folder.
set(CPACK_PACKAGE_NAME morphosphere)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "MorphoSphere")
set(CPACK_PACKAGE_CONTACT "MorphoSphere developers <morphosphere@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "geometric morphometrics of closed surfaces such as brain endocasts")
set(CPACK_PACKAGE_DESCRIPTION "MorphoSphere maps closed genus-0 surfaces (e.g. endocranial casts)
conformally onto the sphere, calibrates the maps on a few homologous
landmarks and remeshes every specimen consistently; it then compares
shapes by Procrustes analysis, PCA, morphs, deformation grids and
displacement and growth maps (Specht, Lebrun & Zollikofer 2007).
The package holds the desktop application morphosphere and the
command-line tool morphosphere-cli.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime)
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends: found by dpkg-shlibdeps from every ELF file in the package (the programs and the module).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
# CHOLMOD runs on any BLAS (its own Depends); the threaded OpenBLAS makes the conformal map ~2x faster
# (docs/developing.md, BLAS), so it is recommended rather than required.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libopenblas0-pthread")
include(CPack)
