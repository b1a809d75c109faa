target_sources(pe_rrtstar_core PRIVATE
  metrics.cpp
  path_csv.cpp)
