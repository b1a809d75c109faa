# Pictures and 3D output of a planning result. cairo stays private to the core library:
# no public header includes it, and the shared library carries the dependency.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

target_sources(pe_rrtstar_core PRIVATE
  colour_scheme.cpp
  path_ply.cpp
  plan_layout.cpp
  plan_png.cpp
  plan_png_legend.cpp
  plan_png_map.cpp)
target_link_libraries(pe_rrtstar_core PRIVATE PkgConfig::CAIRO)
