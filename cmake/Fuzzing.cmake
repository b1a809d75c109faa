# PE_RRTSTAR_FUZZ=ON (clang only) builds the libFuzzer targets of test/fuzz/. Every target
# of the build, the project's libraries included, then gets libFuzzer's coverage
# instrumentation and AddressSanitizer, so use a separate build directory:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DPE_RRTSTAR_FUZZ=ON -DPE_RRTSTAR_BUILD_BENCHMARKS=OFF
# Without the option, test/fuzz/ still builds each target with a replay main (a ctest test).
option(PE_RRTSTAR_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(PE_RRTSTAR_FUZZ_ENABLED OFF)
if(PE_RRTSTAR_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(PE_RRTSTAR_FUZZ_ENABLED ON)
    add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer -g)
    add_link_options(-fsanitize=address)
  else()
    message(WARNING "PE_RRTSTAR_FUZZ needs clang (CXX=clang++); the libFuzzer targets are not built")
  endif()
endif()
