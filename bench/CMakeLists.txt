# Google Benchmark programs, one per module; protocol and results in docs/BENCHMARKS.md.
add_executable(geometry_bench geometry/geometry_bench.cpp)
target_link_libraries(geometry_bench PRIVATE rescueplan::geometry benchmark::benchmark)
rescueplan_warnings(geometry_bench)

add_executable(heuristics_bench heuristics/heuristics_bench.cpp)
target_link_libraries(heuristics_bench PRIVATE rescueplan::heuristics benchmark::benchmark)
rescueplan_warnings(heuristics_bench)

add_executable(smoothing_bench smoothing/smoothing_bench.cpp)
target_link_libraries(smoothing_bench PRIVATE rescueplan::smoothing benchmark::benchmark)
rescueplan_warnings(smoothing_bench)

add_executable(cross_check_bench smoothing/cross_check_bench.cpp)
target_link_libraries(cross_check_bench PRIVATE rescueplan::smoothing rescueplan::formulation fmt::fmt)
rescueplan_warnings(cross_check_bench)

add_executable(exact_bench exact/exact_bench.cpp)
target_link_libraries(exact_bench PRIVATE rescueplan::exact rescueplan::heuristics fmt::fmt)
target_compile_definitions(exact_bench PRIVATE RESCUEPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  RESCUEPLAN_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
rescueplan_warnings(exact_bench)

add_executable(memetic_bench memetic/memetic_bench.cpp)
target_link_libraries(memetic_bench PRIVATE rescueplan::heuristics rescueplan::exact)
target_compile_definitions(memetic_bench PRIVATE RESCUEPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
rescueplan_warnings(memetic_bench)

add_executable(rrt_bench rrt/rrt_bench.cpp)
target_link_libraries(rrt_bench PRIVATE rescueplan::paths rescueplan::formulation fmt::fmt)
rescueplan_warnings(rrt_bench)

add_executable(replan_bench replanning/replan_bench.cpp)
target_link_libraries(replan_bench PRIVATE rescueplan::replanning benchmark::benchmark)
target_compile_definitions(replan_bench PRIVATE RESCUEPLAN_PROJECT_DIR="${PROJECT_SOURCE_DIR}"
                           RESCUEPLAN_BINARY="$<TARGET_FILE:rescueplan>")
add_dependencies(replan_bench rescueplan)  # the command-line benchmarks run it
rescueplan_warnings(replan_bench)
