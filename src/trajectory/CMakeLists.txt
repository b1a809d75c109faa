target_sources(pe_rrtstar_core PRIVATE
  trajectory.cpp)
