// Geodesic graph build and distance-matrix time against the number of discs and of points.
// Scenes: a 20 km x 20 km map, discs of radius 100..500 m placed without overlap where possible (fixed
// seed), points uniformly in free space. See docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/random.h"
#include "geometry/clearance.h"
#include "geometry/obstacle_field.h"
#include "geometry/shortest_paths.h"

namespace {

using rescueplan::geometry::Disc;
using rescueplan::geometry::Point;

constexpr std::uint64_t kSeed = 20240601;
constexpr double kMap = 20000.0;

std::vector<Disc> random_discs(int count) {
  rescueplan::Rng rng(kSeed);
  std::vector<Disc> discs;
  for (int attempt = 0; static_cast<int>(discs.size()) < count; ++attempt) {
    const Disc d{{rng.uniform(0.0, kMap), rng.uniform(0.0, kMap)}, rng.uniform(100.0, 500.0)};
    bool overlaps = false;
    for (const Disc& e : discs) overlaps = overlaps || distance(d.center, e.center) < d.radius + e.radius;
    if (!overlaps || attempt > 100 * count) discs.push_back(d);  // "non-overlapping-ish"
  }
  return discs;
}

std::vector<Point> random_points(const std::vector<Disc>& discs, int count) {
  rescueplan::Rng rng(kSeed + 1);
  const rescueplan::geometry::ObstacleField field(discs);
  std::vector<Point> points;
  while (static_cast<int>(points.size()) < count) {
    const Point p{rng.uniform(0.0, kMap), rng.uniform(0.0, kMap)};
    if (field.is_clear(p)) points.push_back(p);
  }
  return points;
}

void BM_GraphBuild(benchmark::State& state) {
  const auto discs = random_discs(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    rescueplan::geometry::ShortestPaths paths(discs);
    benchmark::DoNotOptimize(paths);
  }
  const auto stats = rescueplan::geometry::ShortestPaths(discs).statistics();
  state.counters["nodes"] = static_cast<double>(stats.nodes);
  state.counters["edges"] = static_cast<double>(stats.edges);
}
BENCHMARK(BM_GraphBuild)->ArgName("discs")->Arg(5)->Arg(50)->Arg(500)->Unit(benchmark::kMillisecond)->UseRealTime();

// The matrix on a prebuilt graph: attaching every point, point-to-point visibility, one Dijkstra per point,
// on one thread and on one per core.
void BM_DistanceMatrix(benchmark::State& state) {
  const auto discs = random_discs(static_cast<int>(state.range(0)));
  const auto points = random_points(discs, static_cast<int>(state.range(1)));
  const rescueplan::geometry::ShortestPaths paths(discs);
  std::size_t unreachable = 0;
  for (auto _ : state) {
    const auto matrix = paths.distance_matrix(points, static_cast<std::size_t>(state.range(2)));
    unreachable = 0;
    for (double d : matrix.values()) unreachable += rescueplan::is_reachable(d) ? 0 : 1;
    benchmark::DoNotOptimize(matrix);
  }
  state.counters["unreachable"] = static_cast<double>(unreachable);
}
BENCHMARK(BM_DistanceMatrix)
    ->ArgNames({"discs", "points", "threads"})  // threads 0: one per core
    ->ArgsProduct({{5, 50, 500}, {15, 100, 1000}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
