# The support-plane accuracy study on generated scenes (docs/accuracy.md): a program that
# prints the table, and a slow test that holds the estimator to the targets on a subset.
add_library(accuracy_study_lib STATIC accuracy_study.cpp return_shape_study.cpp)
target_include_directories(accuracy_study_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accuracy_study_lib PUBLIC pe_rrtstar::core)
pe_rrtstar_set_warnings(accuracy_study_lib)

add_executable(accuracy_study accuracy_main.cpp)
target_link_libraries(accuracy_study PRIVATE accuracy_study_lib)
pe_rrtstar_set_warnings(accuracy_study)

# The steps' single-layer test against the generator's labels (docs/reliability.md).
add_executable(return_shape_study return_shape_main.cpp)
target_link_libraries(return_shape_study PRIVATE accuracy_study_lib)
pe_rrtstar_set_warnings(return_shape_study)
pe_rrtstar_add_test(test_return_shape_study return_shape_study_test.cpp LABELS slow LIBS accuracy_study_lib)

pe_rrtstar_add_test(test_accuracy accuracy_test.cpp LABELS slow LIBS accuracy_study_lib)

# Real airborne data beside PCL's ProgressiveMorphologicalFilter (segmentation: this
# study only, the library does not use it).
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.12 REQUIRED COMPONENTS segmentation)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)
add_executable(isprs_study isprs_study.cpp)
target_include_directories(isprs_study SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(isprs_study PRIVATE pe_rrtstar::core ${PCL_LIBRARIES})

# The studies' bad input: an error naming the problem, before any scene is built (a usage
# error) or when the generator refuses the scene.
function(study_rejects program name expected)
  add_test(NAME ${program}.bad_${name} COMMAND ${program} ${ARGN})
  set_tests_properties(${program}.bad_${name} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
study_rejects(accuracy_study seeds "is not an integer" --seeds x)
study_rejects(accuracy_study option "unknown option" --help)
study_rejects(accuracy_study set "rigid_height" --set rigid_height=0)
study_rejects(accuracy_study preset "unknown scene preset" --presets moon)
study_rejects(isprs_study set_form "usage: isprs_study" data --set ring_tilt)
study_rejects(isprs_study set_name "unknown estimator parameter 'ring_tlt'" data --set ring_tlt=0)
study_rejects(return_shape_study resolution "--resolution 'nan' is not a finite number" --resolution nan)
study_rejects(return_shape_study band "--band '0.3' is not LOW,HIGH" --band 0.3)
study_rejects(return_shape_study preset "unknown scene preset" --presets moon)
study_rejects(return_shape_study size "size" --size 4 --presets garden)
