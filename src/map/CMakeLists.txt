target_sources(pe_rrtstar_core PRIVATE
  grid_index_2d.cpp
  cloud_file_reader.cpp
  cloud_header_check.cpp
  cloud_file_writer.cpp
  floor_grid.cpp
  return_shape.cpp
  near_points_2d.cpp
  point_cloud_map.cpp)
