# PE_RRTSTAR_SANITIZE=ON builds everything with AddressSanitizer and
# UndefinedBehaviorSanitizer (any UB report aborts, so a test that triggers one fails).
option(PE_RRTSTAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PE_RRTSTAR_SANITIZE)
  set(_pe_rrtstar_san -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${_pe_rrtstar_san})
  add_link_options(-fsanitize=address,undefined)
endif()
