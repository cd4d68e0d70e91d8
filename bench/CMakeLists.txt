# Benchmarks: lands with the modules they measure.
