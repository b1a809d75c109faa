# Installs headers, libraries, perrt and a CMake package: find_package(pe_rrtstar) gives
# pe_rrtstar::core and pe_rrtstar::ompl.
include(CMakePackageConfigHelpers)
set(PE_RRTSTAR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pe_rrtstar)

install(TARGETS pe_rrtstar_core pe_rrtstar_ompl EXPORT pe_rrtstarTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS perrt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS pe_rrtstar_planners LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/pe_rrtstar/plugins)
install(DIRECTORY include/pe_rrtstar ompl_plugins/include/pe_rrtstar
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/pe_rrtstar/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pe_rrtstar)

install(EXPORT pe_rrtstarTargets NAMESPACE pe_rrtstar:: DESTINATION ${PE_RRTSTAR_CMAKE_DIR})
configure_package_config_file(cmake/pe_rrtstarConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pe_rrtstarConfig.cmake INSTALL_DESTINATION ${PE_RRTSTAR_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pe_rrtstarConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pe_rrtstarConfig.cmake ${PROJECT_BINARY_DIR}/pe_rrtstarConfigVersion.cmake
        cmake/OmplImportedTarget.cmake DESTINATION ${PE_RRTSTAR_CMAKE_DIR})
