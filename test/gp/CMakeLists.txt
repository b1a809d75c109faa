# tests of the gp module
pe_rrtstar_add_test(test_gp likelihood_test.cpp mvgpr_test.cpp fit_test.cpp training_window_test.cpp)
pe_rrtstar_add_test(test_gp_recovery fit_recovery_test.cpp LABELS slow)
