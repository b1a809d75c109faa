target_sources(pe_rrtstar_core PRIVATE
  traversability.cpp
  fusion.cpp
  estimator_parameters.cpp
  proprioception.cpp
  external_perception.cpp
  splane_estimator.cpp
  lattice_terrain_estimator.cpp)
