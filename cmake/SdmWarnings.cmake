# Warnings on and treated as a contract: the project's own code builds clean with these.
function(sdm_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow 
    -Wnon-virtual-dtor -Woverloaded-virtual)
endfunction()
