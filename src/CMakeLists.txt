# The core library: no OMPL type appears here (see ompl_plugins/ for the OMPL layer).
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
               ${PROJECT_BINARY_DIR}/include/pe_rrtstar/version.h @ONLY)

add_library(pe_rrtstar_core SHARED)
add_library(pe_rrtstar::core ALIAS pe_rrtstar_core)
set_target_properties(pe_rrtstar_core PROPERTIES
  OUTPUT_NAME pe_rrtstar_core EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(pe_rrtstar_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pe_rrtstar_core
  PUBLIC Eigen3::Eigen
  PRIVATE pe_rrtstar_pcl Boost::boost)
pe_rrtstar_set_warnings(pe_rrtstar_core)

# One folder a concept; each adds its sources.
add_subdirectory(common)
add_subdirectory(map)
add_subdirectory(plane)
add_subdirectory(gp)
add_subdirectory(trajectory)
add_subdirectory(scene)
add_subdirectory(metrics)
add_subdirectory(estimation)
add_subdirectory(config)
add_subdirectory(report)
