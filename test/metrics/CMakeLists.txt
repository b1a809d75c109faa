# tests of the metrics module
pe_rrtstar_add_test(test_metrics test_metrics.cpp)
pe_rrtstar_add_test(test_reachability test_reachability.cpp)
