pe_rrtstar_add_test(test_map grid_index_2d_test.cpp point_cloud_map_test.cpp cloud_file_test.cpp floor_grid_test.cpp
                    return_shape_test.cpp near_points_2d_test.cpp)
