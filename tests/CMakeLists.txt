# One GoogleTest executable per module, in tests/<module>/, each declared with
#   rescueplan_add_test(<module>_tests <sources>... LIBS <libraries>... [DEPENDS <targets>...]
#                       [SLOW <gtest patterns>...])
# ctest names each test "<executable>.<Suite>.<Test>", so `ctest -R <module>` selects a module. Tests matching
# a SLOW pattern (e.g. "TimeLimit.*") get the ctest label `slow`, so `ctest -LE slow` is the fast suite.
# Tests run from the project root; RESCUEPLAN_TEST_DATA_DIR and RESCUEPLAN_PROJECT_DIR name tests/data and
# the root for those that need absolute paths. Nothing outside the checkout is read.
include(GoogleTest)

function(rescueplan_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBS;DEPENDS;SLOW")
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    RESCUEPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    RESCUEPLAN_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  rescueplan_warnings(${name})
  set(discover TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(ARG_SLOW STREQUAL "*")
    gtest_discover_tests(${name} ${discover} PROPERTIES LABELS slow)
  elseif(ARG_SLOW)
    list(JOIN ARG_SLOW ":" slow)
    gtest_discover_tests(${name} ${discover} TEST_FILTER "-${slow}")
    gtest_discover_tests(${name} ${discover} TEST_FILTER "${slow}" PROPERTIES LABELS slow)
  else()
    gtest_discover_tests(${name} ${discover})
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(formulation)
add_subdirectory(exact)
add_subdirectory(validation)
add_subdirectory(heuristics)
add_subdirectory(memetic)
add_subdirectory(paths)
add_subdirectory(smoothing)
add_subdirectory(pipeline)
add_subdirectory(replanning)
add_subdirectory(app)
add_subdirectory(viewer)
add_subdirectory(browser)
add_subdirectory(interchange)
add_subdirectory(fuzz)
