# Examples: small standalone programs showing the OMPL layer from a user's side.
add_executable(simple_setup_example simple_setup_example.cpp)
target_link_libraries(simple_setup_example PRIVATE pe_rrtstar::ompl)
pe_rrtstar_set_warnings(simple_setup_example)
# Run as the ctest test ompl_simple_setup_example (registered in test/ompl).
