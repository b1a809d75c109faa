target_sources(pe_rrtstar_core PRIVATE ini_file.cpp estimator_config.cpp plan_config.cpp)
