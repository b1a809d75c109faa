target_sources(pe_rrtstar_core PRIVATE text_io.cpp)
