# The OMPL layer: adapts the core to OMPL's interfaces.
add_library(pe_rrtstar_ompl SHARED)
add_library(pe_rrtstar::ompl ALIAS pe_rrtstar_ompl)
set_target_properties(pe_rrtstar_ompl PROPERTIES
  OUTPUT_NAME pe_rrtstar_ompl EXPORT_NAME ompl
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(pe_rrtstar_ompl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pe_rrtstar_ompl PUBLIC pe_rrtstar::core ompl::ompl PRIVATE fcl)
pe_rrtstar_set_warnings(pe_rrtstar_ompl)
target_sources(pe_rrtstar_ompl PRIVATE
  src/planar_state_space.cpp)
