# tests of the trajectory module
pe_rrtstar_add_test(test_trajectory test_tum.cpp)
