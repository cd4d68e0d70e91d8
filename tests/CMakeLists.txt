# One GoogleTest executable per module, in tests/<module>/. A module's tests may use
#   rescueplan_add_test(<module>_tests <sources>... LIBS <libraries>...)
# ctest names each test "<executable>.<Suite>.<Test>", so `ctest -R <module>` selects a module. Tests run
# from the project root, so fixtures are named "tests/data/...".
include(GoogleTest)

function(rescueplan_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBS")
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  rescueplan_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(geometry)
add_subdirectory(formulation)
add_subdirectory(exact)
add_subdirectory(validation)
add_subdirectory(heuristics)
add_subdirectory(memetic)
add_subdirectory(paths)
add_subdirectory(smoothing)
add_subdirectory(pipeline)
add_subdirectory(app)
