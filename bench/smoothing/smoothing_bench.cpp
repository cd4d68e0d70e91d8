// Ceres smoothing and the Ipopt cross-check on synthetic zig-zag routes of a given number of waypoints
// (5 m spacing, a disc beside every other corner, ground turning radius 10 m). See docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "smoothing/ipopt_cross_check.h"
#include "smoothing/smoother.h"

namespace {

using rescueplan::smoothing::SmoothingInput;
using rescueplan::smoothing::SmoothingOptions;

// A zig-zag of 50 m legs (10 waypoints each after resampling), fixed every 10th corner, with discs set
// back from the inside of alternate corners so that clearance terms are present but the input is clear.
SmoothingInput zigzag(int waypoints) {
  SmoothingInput input;
  const int corners = std::max(2, waypoints / 10);
  for (int k = 0; k <= corners; ++k) {
    input.path.push_back({40.0 * k, (k % 2) ? 30.0 : 0.0});
    if (k % 10 == 0 || k == corners) input.fixed_indices.push_back(static_cast<std::size_t>(k));
    if (k % 4 == 1) input.blocking_discs.push_back({{40.0 * k, 42.0}, 6.0});
  }
  input.min_turn_radius_m = 10.0;
  return input;
}

void BM_CeresSmoothing(benchmark::State& state) {
  const SmoothingInput input = zigzag(static_cast<int>(state.range(0)));
  const SmoothingOptions options;
  for (auto _ : state) {
    auto result = rescueplan::smoothing::smooth_path(input, options);
    benchmark::DoNotOptimize(result);
    state.counters["points"] = static_cast<double>(result.path.size());
    state.counters["iterations"] = result.iterations;
    state.counters["min_radius_m"] = result.min_radius_after_m;
  }
}
BENCHMARK(BM_CeresSmoothing)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_IpoptCrossCheck(benchmark::State& state) {
  const SmoothingInput input = zigzag(static_cast<int>(state.range(0)));
  const SmoothingOptions options;
  for (auto _ : state) {
    auto result = rescueplan::smoothing::cross_check_with_ipopt(input, options);
    benchmark::DoNotOptimize(result);
    state.counters["ceres_s"] = result.ceres_time_s;
    state.counters["ipopt_s"] = result.ipopt_time_s;
    state.counters["ipopt_iter"] = result.ipopt_iterations;
    state.counters["max_diff_m"] = result.max_waypoint_difference_m;
    state.counters["rel_obj_diff"] = std::abs(result.ipopt_objective - result.ceres_objective) / result.ceres_objective;
  }
}
BENCHMARK(BM_IpoptCrossCheck)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
