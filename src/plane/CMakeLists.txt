target_sources(pe_rrtstar_core PRIVATE
  height_plane.cpp
  orientation.cpp
  surf_plane.cpp)
