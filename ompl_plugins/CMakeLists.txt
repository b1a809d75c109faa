# The OMPL layer: adapts the core to OMPL's interfaces.
add_library(pe_rrtstar_ompl SHARED)
add_library(pe_rrtstar::ompl ALIAS pe_rrtstar_ompl)
set_target_properties(pe_rrtstar_ompl PROPERTIES
  OUTPUT_NAME pe_rrtstar_ompl EXPORT_NAME ompl
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(pe_rrtstar_ompl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)  # PERRTstar's prefetch_estimates helper thread
target_link_libraries(pe_rrtstar_ompl PUBLIC pe_rrtstar::core ompl::ompl PRIVATE fcl Threads::Threads)
pe_rrtstar_set_warnings(pe_rrtstar_ompl)
target_sources(pe_rrtstar_ompl PRIVATE
  src/planar_state_space.cpp
  src/obstacle_set.cpp
  src/body_collision.cpp
  src/terrain_validity_checker.cpp
  src/terrain_motion_validator.cpp
  src/terrain_setup.cpp
  src/terrain_problem.cpp
  src/traversability_objective.cpp
  src/path_cost.cpp
  src/perrtstar.cpp
  src/estimate_prefetcher.cpp
  src/grid_terrain_estimator.cpp
  src/prev_map_rrtstar.cpp
  src/planner_factory.cpp)

# Plugins: PlannerRegistry loads shared libraries exporting a named factory (Boost.DLL).
set(PE_RRTSTAR_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/pe_rrtstar/plugins)
target_sources(pe_rrtstar_ompl PRIVATE src/planner_registry.cpp)
target_link_libraries(pe_rrtstar_ompl PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_definitions(pe_rrtstar_ompl PRIVATE PE_RRTSTAR_PLUGIN_RELATIVE_DIR="${PE_RRTSTAR_PLUGIN_DIR}")

# The project's own plugin, beside the program in the build tree as in an installed prefix.
add_library(pe_rrtstar_planners MODULE plugin/builtin_planners_plugin.cpp)
target_link_libraries(pe_rrtstar_planners PRIVATE pe_rrtstar_ompl)
set_target_properties(pe_rrtstar_planners PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${PE_RRTSTAR_PLUGIN_DIR}
  INSTALL_RPATH "$ORIGIN/../..")
pe_rrtstar_set_warnings(pe_rrtstar_planners)
