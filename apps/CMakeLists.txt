add_executable(perrt
  perrt/main.cpp
  perrt/cli.cpp
  perrt/surf_command.cpp
  perrt/scene_command.cpp
  perrt/eval_command.cpp
  perrt/reachable_command.cpp
  perrt/estimate_command.cpp
  perrt/planning.cpp
  perrt/plan_command.cpp
  perrt/benchmark_command.cpp
  perrt/planners_command.cpp)
target_include_directories(perrt PRIVATE perrt)
target_link_libraries(perrt PRIVATE pe_rrtstar::core pe_rrtstar::ompl Boost::program_options nlohmann_json::nlohmann_json)
pe_rrtstar_set_warnings(perrt)
