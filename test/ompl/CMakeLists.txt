pe_rrtstar_add_test(test_ompl_layer planar_state_space_test.cpp LIBS pe_rrtstar::ompl)
