# Every dependency comes from Debian bookworm; scripts/install-deps.sh installs them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem)
find_package(nlohmann_json 3.10 REQUIRED)

# PCL's configuration on bookworm pulls in VTK, whose own config fails on a missing MPI
# target; nothing here renders, so VTK is kept out of the configuration entirely.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search sample_consensus filters)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)

find_package(ompl REQUIRED)
include(${CMAKE_CURRENT_LIST_DIR}/OmplImportedTarget.cmake)
find_package(fcl REQUIRED)

# PCL exports plain variables; the core links it privately (no PCL type appears in a
# public header), so this target never leaves the build tree.
add_library(pe_rrtstar_pcl INTERFACE)
target_include_directories(pe_rrtstar_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(pe_rrtstar_pcl INTERFACE ${PCL_LIBRARIES})
