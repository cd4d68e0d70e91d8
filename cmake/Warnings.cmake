# Warnings as errors for our own targets only; third-party headers come in as SYSTEM includes.
function(rescueplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(RESCUEPLAN_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's own manual says -Wmaybe-uninitialized gives false positives under -fsanitize (it fires inside
    # libstdc++'s <regex> and <variant>); it stays an error in the normal build, which is the one that judges.
    target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
  endif()
endfunction()
