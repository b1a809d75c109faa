target_sources(pe_rrtstar_core PRIVATE
  orientation.cpp
  surf_plane.cpp)
