pe_rrtstar_add_test(test_ompl_layer planar_state_space_test.cpp planar_nearest_neighbors_test.cpp LIBS pe_rrtstar::ompl)
pe_rrtstar_add_test(test_ompl_checker checker_test.cpp body_collision_test.cpp LIBS pe_rrtstar::ompl fcl)
pe_rrtstar_add_test(test_ompl_objective objective_test.cpp LIBS pe_rrtstar::ompl)
pe_rrtstar_add_test(test_ompl_terrain_problem terrain_problem_test.cpp LIBS pe_rrtstar::ompl)
pe_rrtstar_add_test(test_ompl_perrtstar perrtstar_test.cpp estimate_prefetcher_test.cpp LIBS pe_rrtstar::ompl)
pe_rrtstar_add_test(test_ompl_planners planner_factory_test.cpp LIBS pe_rrtstar::ompl)
pe_rrtstar_add_test(test_ompl_registry planner_registry_test.cpp LIBS pe_rrtstar::ompl)
# Generated scenes judged against their ground truth; about 30 s on two cores.
pe_rrtstar_add_test(test_ompl_scene_planning scene_planning_test.cpp LABELS slow LIBS pe_rrtstar::ompl)
target_compile_definitions(test_ompl_registry PRIVATE
  PE_RRTSTAR_TEST_PLUGIN="$<TARGET_FILE:pe_rrtstar_planners>"
  PE_RRTSTAR_TEST_NOT_A_PLUGIN="$<TARGET_FILE:pe_rrtstar_core>")
add_dependencies(test_ompl_registry pe_rrtstar_planners)

# The plain-OMPL example (examples/) runs standalone as a test.
if(TARGET simple_setup_example)
  add_test(NAME ompl_simple_setup_example COMMAND simple_setup_example)
  set_tests_properties(ompl_simple_setup_example PROPERTIES LABELS "unit;example" TIMEOUT 60)
endif()
