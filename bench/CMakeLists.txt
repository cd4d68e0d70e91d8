# Benchmarks: lands with the modules they measure.
add_executable(smoothing_bench smoothing_bench.cpp)
target_link_libraries(smoothing_bench PRIVATE rescueplan::smoothing benchmark::benchmark)
rescueplan_warnings(smoothing_bench)
