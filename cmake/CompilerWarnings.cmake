# Warnings for the project's own targets; third-party headers come in as SYSTEM includes.
function(dynalabel_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wno-psabi)
endfunction()
