#include "formulation/load_instance.h"

#include "formulation/scenario_io.h"

namespace rescueplan {

Instance load_instance(const std::filesystem::path& path, const BenchmarkOptions& options) {
  return is_benchmark_file(path) ? read_benchmark(path, options) : read_scenario(path);
}

}  // namespace rescueplan
