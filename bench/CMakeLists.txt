# Benchmarks: lands with the modules they measure.
add_executable(heuristics_bench heuristics_bench.cpp)
target_link_libraries(heuristics_bench PRIVATE rescueplan::heuristics benchmark::benchmark)
rescueplan_warnings(heuristics_bench)
