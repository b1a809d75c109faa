# tests of the scene module
pe_rrtstar_add_test(test_scene_grid test_grid.cpp)
pe_rrtstar_add_test(test_scene_terrain test_terrain.cpp)
pe_rrtstar_add_test(test_scene_generate test_scene.cpp LABELS slow)
pe_rrtstar_add_test(test_scene_cli test_scene_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_scene_cli PRIVATE PERRT_EXECUTABLE="$<TARGET_FILE:perrt>")
add_dependencies(test_scene_cli perrt)
