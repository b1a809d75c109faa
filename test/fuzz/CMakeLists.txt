# libFuzzer targets (see docs/reliability.md).
#  * Always: <target>_replay, a normal program with replay_main.cpp that runs the committed
#    seed corpus corpus/<target>/ through the target; registered as a fast ctest test.
#  * With PE_RRTSTAR_FUZZ=ON and clang: <target>, the real fuzzer (-fsanitize=fuzzer), e.g.
#      CC=clang CXX=clang++ cmake -S . -B build-fuzz -DPE_RRTSTAR_FUZZ=ON -DPE_RRTSTAR_BUILD_BENCHMARKS=OFF
#      cmake --build build-fuzz --target fuzz_tum fuzz_ini_config fuzz_cloud fuzz_surf_plane
#      build-fuzz/bin/fuzz_tum -max_total_time=60 CORPUS_DIR test/fuzz/corpus/fuzz_tum
set(_pe_rrtstar_fuzz_targets fuzz_ini_config fuzz_tum fuzz_cloud fuzz_surf_plane)

foreach(t ${_pe_rrtstar_fuzz_targets})
  add_executable(${t}_replay ${t}.cpp replay_main.cpp)
  target_link_libraries(${t}_replay PRIVATE pe_rrtstar::core)
  pe_rrtstar_set_warnings(${t}_replay)
  add_test(NAME ${t}_replay COMMAND ${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(${t}_replay PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
  if(PE_RRTSTAR_FUZZ_ENABLED)
    add_executable(${t} ${t}.cpp)
    target_link_libraries(${t} PRIVATE pe_rrtstar::core)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
    pe_rrtstar_set_warnings(${t})
  endif()
endforeach()
