cmake_minimum_required(VERSION 3.16)
project(pe_rrtstar VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "PE-RRT*: support-plane estimation under vegetation and planning for OMPL")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(PE_RRTSTAR_BUILD_TESTS "Build the gtest suites" ON)
option(PE_RRTSTAR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(GNUInstallDirs)
# Installed programs find the installed libraries wherever the prefix is moved.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(cmake/CompilerWarnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Fuzzing.cmake)
include(cmake/Dependencies.cmake)

add_subdirectory(src)
add_subdirectory(ompl_plugins)
add_subdirectory(apps)
add_subdirectory(examples)

if(PE_RRTSTAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(PE_RRTSTAR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/Install.cmake)
