# Warnings for the project's own targets only (dependencies are included as SYSTEM).
function(pe_rrtstar_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
