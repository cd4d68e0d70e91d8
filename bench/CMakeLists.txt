# Benchmarks: lands with the modules they measure.
add_executable(exact_bench exact_bench.cpp)
target_link_libraries(exact_bench PRIVATE rescueplan::formulation fmt::fmt)
target_compile_definitions(exact_bench PRIVATE RESCUEPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
rescueplan_warnings(exact_bench)
