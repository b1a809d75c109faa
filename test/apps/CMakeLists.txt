pe_rrtstar_add_test(test_perrt_cli perrt_cli_test.cpp)
target_compile_definitions(test_perrt_cli PRIVATE PERRT_EXECUTABLE="$<TARGET_FILE:perrt>")
add_dependencies(test_perrt_cli perrt)
