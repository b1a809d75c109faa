find_package(GTest REQUIRED)
include(GoogleTest)

# pe_rrtstar_add_test(NAME src... [LABELS l...] [LIBS lib...]): one gtest binary; unlabelled,
# each test case is a ctest test. Label slow suites "slow" so that `ctest -LE slow` is quick.
function(pe_rrtstar_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE pe_rrtstar::core test_support GTest::gtest_main ${T_LIBS})
  pe_rrtstar_set_warnings(${name})
  # A labelled suite is one ctest test (gtest_discover_tests would drop all but the first
  # label); the others are one ctest test per test case.
  if(T_LABELS)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "unit;${T_LABELS}" TIMEOUT 900)
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endfunction()

add_library(test_support STATIC support/test_clouds.cpp support/run_command.cpp)
target_include_directories(test_support PUBLIC support)
target_link_libraries(test_support PUBLIC pe_rrtstar::core)
target_compile_definitions(test_support PUBLIC
  PE_RRTSTAR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

add_subdirectory(common)
add_subdirectory(map)
add_subdirectory(plane)
add_subdirectory(gp)
add_subdirectory(trajectory)
add_subdirectory(scene)
add_subdirectory(metrics)
add_subdirectory(estimation)
add_subdirectory(config)
add_subdirectory(report)
add_subdirectory(accuracy)
add_subdirectory(apps)
add_subdirectory(ompl)
add_subdirectory(downstream)
add_subdirectory(fuzz)
