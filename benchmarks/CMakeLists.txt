# Google Benchmark programs (not tests): run them by hand, see docs/benchmarks.md.
find_package(benchmark REQUIRED)

# pe_rrtstar_add_benchmark(NAME src... [LIBS lib...])
function(pe_rrtstar_add_benchmark name)
  cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
  add_executable(${name} ${B_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE pe_rrtstar::core benchmark::benchmark ${B_LIBS})
  pe_rrtstar_set_warnings(${name})
endfunction()

pe_rrtstar_add_benchmark(bench_surf_plane surf_plane_benchmark.cpp LIBS pe_rrtstar_pcl)
pe_rrtstar_add_benchmark(bench_gp gp_benchmark.cpp)

pe_rrtstar_add_benchmark(bench_estimator estimator_benchmark.cpp)
pe_rrtstar_add_benchmark(bench_planner planner_benchmark.cpp LIBS pe_rrtstar::ompl)
# Memory over solve()/clear() cycles (docs/reliability.md); a plain program, no Google Benchmark.
pe_rrtstar_add_benchmark(planner_cycles planner_cycles.cpp LIBS pe_rrtstar::ompl)
pe_rrtstar_add_benchmark(bench_nearest_neighbors nearest_neighbors_benchmark.cpp LIBS pe_rrtstar::ompl)
