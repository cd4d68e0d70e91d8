#pragma once

#include <filesystem>

#include "formulation/benchmark_io.h"
#include "formulation/instance.h"

namespace rescueplan {

// Any file a command accepts as a scenario: a JSON scenario, or a CVRPLIB/TSPLIB benchmark file (.vrp, .tsp)
// read with `options`. Throws InputError naming the file, the field and the problem.
Instance load_instance(const std::filesystem::path& path, const BenchmarkOptions& options = {});

}  // namespace rescueplan
