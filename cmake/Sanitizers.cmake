# RESCUEPLAN_SANITIZE=ON builds everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/build
# --sanitize, into build-sanitize/). Any report aborts the process, so a test that triggers one fails.
option(RESCUEPLAN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(RESCUEPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
