pe_rrtstar_add_test(test_perrt_cli perrt_cli_test.cpp)
pe_rrtstar_add_test(test_perrt_plan perrt_plan_test.cpp LABELS slow)
pe_rrtstar_add_test(test_bad_input bad_input_test.cpp)
pe_rrtstar_add_test(test_perrt_estimate perrt_estimate_test.cpp)
foreach(t test_perrt_cli test_perrt_plan test_bad_input test_perrt_estimate)
  target_compile_definitions(${t} PRIVATE PERRT_EXECUTABLE="$<TARGET_FILE:perrt>")
  add_dependencies(${t} perrt pe_rrtstar_planners)
endforeach()

add_test(NAME benchmark_planner_arena
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_statistics_test.sh $<TARGET_FILE:perrt>
                 ${CMAKE_CURRENT_BINARY_DIR}/planner_arena)
set_tests_properties(benchmark_planner_arena PROPERTIES LABELS "unit;benchmark" TIMEOUT 300)

if(PE_RRTSTAR_BUILD_BENCHMARKS)  # bench_planner is one of them
  add_test(NAME planner_ab_script
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/planner_ab_test.sh ${PROJECT_SOURCE_DIR}/scripts/planner-ab.sh
                   $<TARGET_FILE:bench_planner>)
  set_tests_properties(planner_ab_script PROPERTIES LABELS "unit;benchmark" TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
