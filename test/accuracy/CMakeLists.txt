# The support-plane accuracy study on generated scenes (docs/accuracy.md): a program that
# prints the table, and a slow test that holds the estimator to the targets on a subset.
add_library(accuracy_study_lib STATIC accuracy_study.cpp)
target_include_directories(accuracy_study_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accuracy_study_lib PUBLIC pe_rrtstar::core)
pe_rrtstar_set_warnings(accuracy_study_lib)

add_executable(accuracy_study accuracy_main.cpp)
target_link_libraries(accuracy_study PRIVATE accuracy_study_lib)
pe_rrtstar_set_warnings(accuracy_study)

pe_rrtstar_add_test(test_accuracy accuracy_test.cpp LABELS slow LIBS accuracy_study_lib)

# Real airborne data beside PCL's ProgressiveMorphologicalFilter (segmentation: this
# study only, the library does not use it).
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.12 REQUIRED COMPONENTS segmentation)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)
add_executable(isprs_study isprs_study.cpp)
target_include_directories(isprs_study SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(isprs_study PRIVATE pe_rrtstar::core ${PCL_LIBRARIES})

# The study's bad input: a usage error naming the problem (exit 2), before any scene is built.
foreach(bad "seeds;--seeds;x;is not an integer" "option;--help;unknown option" "set;--set;rigid_height=0;rigid_height"
            "preset;--presets;moon;unknown scene preset")
  list(POP_FRONT bad name)
  list(POP_BACK bad expected)
  add_test(NAME accuracy_study.bad_${name} COMMAND accuracy_study ${bad})
  set_tests_properties(accuracy_study.bad_${name} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${expected}")
endforeach()
