pe_rrtstar_add_test(test_estimation fusion_test.cpp traversability_test.cpp estimator_parameters_test.cpp
                    splane_estimator_test.cpp angle_variance_scale_test.cpp depth_trend_test.cpp
                    tilt_trend_test.cpp lattice_terrain_estimator_test.cpp)
