# Install rules: headers, the module libraries, the CLI, a CMake package
# (find_package(gaplan CONFIG) -> gaplan::gaplan) and a pkg-config file gaplan.pc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GAPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaplan CACHE STRING "Where gaplanConfig.cmake goes")
set(_gaplan_libs)
foreach(m IN LISTS GAPLAN_MODULES)
  list(APPEND _gaplan_libs gaplan_${m})
endforeach()
set_target_properties(gaplan PROPERTIES EXPORT_NAME gaplan)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/gaplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS ${_gaplan_libs} gaplan EXPORT gaplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS gaplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT gaplanTargets NAMESPACE gaplan:: FILE gaplanTargets.cmake DESTINATION ${GAPLAN_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gaplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/gaplanConfig.cmake INSTALL_DESTINATION ${GAPLAN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gaplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gaplanConfig.cmake ${PROJECT_BINARY_DIR}/gaplanConfigVersion.cmake
        DESTINATION ${GAPLAN_INSTALL_CMAKEDIR})

# pkg-config: static libraries, so every module in link order (last module first).
set(_pc_libs "")
foreach(m IN LISTS GAPLAN_MODULES)
  set(_pc_libs "-lgaplan_${m} ${_pc_libs}")
endforeach()
string(STRIP "${_pc_libs}" GAPLAN_PC_LIBS)
# Relocatable: the prefix is found from where gaplan.pc is (cmake --install --prefix works).
file(RELATIVE_PATH GAPLAN_PC_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${PROJECT_SOURCE_DIR}/cmake/gaplan.pc.in ${PROJECT_BINARY_DIR}/gaplan.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/gaplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# What gaplan reads beside its install (apps/data_lookup.hpp): the recordings and maps
# under share/gaplan/data, and the examples, so that an installed gaplan runs every suite
# from any folder.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gaplan/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gaplan/examples)
