find_package(GTest REQUIRED)
include(GoogleTest)

# pe_rrtstar_add_test(NAME src... [LABELS l...] [LIBS lib...]): one gtest binary, each
# test case a ctest test. Label slow tests "slow" so that `ctest -LE slow` is a quick loop.
function(pe_rrtstar_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE pe_rrtstar::core test_support GTest::gtest_main ${T_LIBS})
  pe_rrtstar_set_warnings(${name})
  set(labels unit ${T_LABELS})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${labels}"
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

add_library(test_support STATIC support/test_clouds.cpp support/run_command.cpp)
target_include_directories(test_support PUBLIC support)
target_link_libraries(test_support PUBLIC pe_rrtstar::core)
target_compile_definitions(test_support PUBLIC
  PE_RRTSTAR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

add_subdirectory(map)
add_subdirectory(plane)
add_subdirectory(apps)
add_subdirectory(ompl)
add_subdirectory(downstream)
