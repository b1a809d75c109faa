target_sources(pe_rrtstar_core PRIVATE
  grid.cpp
  preset.cpp
  terrain.cpp
  scene_generator.cpp
  scene_writer.cpp
  ground_truth.cpp)
target_link_libraries(pe_rrtstar_core PRIVATE nlohmann_json::nlohmann_json)
