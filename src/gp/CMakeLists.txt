target_sources(pe_rrtstar_core PRIVATE
  gp_internal.cpp
  likelihood.cpp
  mvgpr.cpp
  fit.cpp
  training_window.cpp)

# LBFGSpp (Debian liblbfgspp-dev) is header-only and ships no CMake config; it is used only
# inside fit.cpp, so it stays out of the public headers and the exported interface.
find_path(LBFGSPP_INCLUDE_DIR NAMES LBFGSB.h PATHS /usr/include)
if(NOT LBFGSPP_INCLUDE_DIR)
  message(FATAL_ERROR "LBFGSpp (LBFGSB.h) not found: install liblbfgspp-dev (scripts/install-deps.sh)")
endif()
target_include_directories(pe_rrtstar_core SYSTEM PRIVATE ${LBFGSPP_INCLUDE_DIR})
