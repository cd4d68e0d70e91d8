# The readers' fuzz target. `reader_fuzz_replay` (any compiler) replays the fixtures under tests/data and
# deterministic mutations of them; it is a ctest test, and under scripts/build --sanitize it runs with ASan and
# UBSan. With clang and -DRESCUEPLAN_FUZZ=ON, `reader_fuzzer` is the libFuzzer binary for open-ended runs:
#   build-fuzz/bin/reader_fuzzer -max_total_time=600 tests/data/fuzz tests/data/scenarios tests/data/plans
add_library(reader_fuzz_target OBJECT reader_fuzz_target.cpp)
target_link_libraries(reader_fuzz_target PRIVATE rescueplan::formulation)
rescueplan_warnings(reader_fuzz_target)

add_executable(reader_fuzz_replay replay_main.cpp)
target_link_libraries(reader_fuzz_replay PRIVATE reader_fuzz_target rescueplan::formulation)
rescueplan_warnings(reader_fuzz_replay)
add_test(NAME fuzz.reader_replay
  COMMAND reader_fuzz_replay tests/data/fuzz tests/data/scenarios tests/data/plans tests/data/validation
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(fuzz.reader_replay PROPERTIES LABELS fuzz)

option(RESCUEPLAN_FUZZ "Build the libFuzzer binary (clang only)" OFF)
if(RESCUEPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RESCUEPLAN_FUZZ needs clang (CXX=clang++)")
  endif()
  add_executable(reader_fuzzer $<TARGET_OBJECTS:reader_fuzz_target>)
  target_compile_options(reader_fuzz_target PRIVATE -fsanitize=fuzzer-no-link)
  target_link_libraries(reader_fuzzer PRIVATE rescueplan::formulation)
  target_link_options(reader_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
