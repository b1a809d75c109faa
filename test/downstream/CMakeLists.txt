# Installs the project into a scratch prefix and builds a separate project against it with
# find_package(pe_rrtstar), as an existing OMPL pipeline would.
add_test(NAME downstream_find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_downstream.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/project ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(downstream_find_package PROPERTIES LABELS "package" TIMEOUT 600)
