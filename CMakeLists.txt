cmake_minimum_required(VERSION 3.25)
project(rescueplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RESCUEPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RESCUEPLAN_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Every dependency is found here, even those whose module lands later, so that a configure proves the
# machine has them all.
include(cmake/Dependencies.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Warnings.cmake)
include(cmake/SolverModules.cmake)

# Modules in data-flow order; each links only modules before it.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(formulation)
add_subdirectory(heuristics)
add_subdirectory(paths)
add_subdirectory(smoothing)
add_subdirectory(validation)
add_subdirectory(pipeline)
add_subdirectory(replanning)
add_subdirectory(viewer)
add_subdirectory(interchange)
add_subdirectory(app)

if(RESCUEPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RESCUEPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
