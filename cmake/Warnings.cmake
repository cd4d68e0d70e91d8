# Warnings as errors for our own targets only; third-party headers come in as SYSTEM includes.
function(rescueplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()
