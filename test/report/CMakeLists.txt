# The tests read rendered PNGs back with cairo, so they link it themselves.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# Suites are named report_*, so that `ctest -R report` selects them.
pe_rrtstar_add_test(test_report plan_png_test.cpp path_ply_test.cpp colour_scheme_test.cpp
                    LIBS PkgConfig::CAIRO)
