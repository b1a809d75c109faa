# tests of the common module
pe_rrtstar_add_test(test_common geometry_test.cpp integer_floor_test.cpp lowest_test.cpp sharded_cache_test.cpp)
