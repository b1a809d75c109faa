target_sources(pe_rrtstar_core PRIVATE
  metrics.cpp
  reachability.cpp
  path_csv.cpp)
