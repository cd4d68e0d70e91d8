// Informed-RRT* legs against exact geodesics on every leg of a scenario (default data/scenarios/paper-15.json):
// all ordered pairs of locations (base->task, task->task, task->base) for both vehicle kinds. Legs whose
// straight segment is clear return at once (no planning) and are counted apart; the RRT* rows are over the
// blocked legs only. Prints Markdown tables; protocol and results in docs/BENCHMARKS.md.
//
//   rrt_bench [scenario.json] [seed]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "formulation/leg_paths.h"
#include "formulation/load_instance.h"
#include "geometry/obstacle_field.h"
#include "heuristics/rrt/rrt_legs.h"

namespace {

using rescueplan::Instance;
using rescueplan::VehicleKind;
using rescueplan::heuristics::LegStatus;
using rescueplan::heuristics::RrtLegs;
using rescueplan::heuristics::RrtOptions;

struct Leg {
  VehicleKind kind;
  std::size_t from, to;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

void run_row(const Instance& instance, const std::vector<Leg>& blocked, const std::string& budget, RrtOptions options) {
  const RrtLegs legs(instance, options);
  std::vector<double> gaps, times, iterations, before;
  std::size_t solved = 0;
  const auto started = std::chrono::steady_clock::now();
  for (const Leg& leg : blocked) {
    const auto result = legs.plan(leg.kind, leg.from, leg.to);
    times.push_back(result.report.planning_time_s);
    iterations.push_back(static_cast<double>(result.report.iterations));
    if (result.report.status != LegStatus::solved) continue;
    ++solved;
    gaps.push_back(result.report.gap_percent);
    before.push_back(100.0 * (result.report.rrt_length_m - result.report.geodesic_length_m) /
                     result.report.geodesic_length_m);
  }
  const double total = seconds_since(started);
  fmt::print("| {} | {} of {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.0f} | {:.3f} | {:.1f} |\n", budget, solved,
             blocked.size(), mean(before), mean(gaps), percentile(gaps, 0.5), percentile(gaps, 0.9),
             gaps.empty() ? NAN : *std::max_element(gaps.begin(), gaps.end()), mean(iterations), mean(times), total);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "data/scenarios/paper-15.json";
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const Instance instance = rescueplan::load_instance(file);

  std::vector<Leg> blocked;
  std::size_t straight = 0;
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground}) {
    const rescueplan::geometry::ObstacleField field(instance.blocking_discs(kind));
    for (std::size_t i = 0; i <= instance.num_tasks(); ++i)
      for (std::size_t j = 0; j <= instance.num_tasks(); ++j) {
        if (i == j) continue;
        if (field.is_clear(instance.location(i), instance.location(j)))
          ++straight;
        else
          blocked.push_back({kind, i, j});
      }
  }
  fmt::print("scenario {} ({} tasks, {} obstacles), seed {}: {} ordered legs, {} straight (clear), {} blocked\n\n", file,
             instance.num_tasks(), instance.obstacles().size(), seed, straight + blocked.size(), straight,
             blocked.size());

  // The exact geodesic for the same legs: graph build, then each leg as geodesic_legs() returns it.
  auto t = std::chrono::steady_clock::now();
  const auto exact = rescueplan::geodesic_legs(instance);
  const double build_s = seconds_since(t);
  std::vector<double> exact_times;
  for (const Leg& leg : blocked) {
    t = std::chrono::steady_clock::now();
    (void)exact->leg(leg.kind, leg.from, leg.to);
    exact_times.push_back(seconds_since(t));
  }
  fmt::print("exact geodesic: graphs for both kinds {:.3f} ms, per blocked leg mean {:.3f} ms (max {:.3f} ms)\n\n",
             1e3 * build_s, 1e3 * mean(exact_times),
             1e3 * *std::max_element(exact_times.begin(), exact_times.end()));

  fmt::print(
      "| budget per leg | solved | gap before post-processing, mean % | gap mean % | gap median % | gap p90 % | gap max % "
      "| iterations mean | time per leg s | total s |\n");
  fmt::print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (double budget_s : {0.05, 0.2, 1.0}) {
    RrtOptions options;
    options.time_budget_s = budget_s;
    options.seed = seed;
    run_row(instance, blocked, fmt::format("{} s", budget_s), options);
  }
  for (std::uint64_t n : {1000u, 10000u}) {
    RrtOptions options;
    options.iterations = n;
    options.seed = seed;
    run_row(instance, blocked, fmt::format("{} iterations", n), options);
  }
  return 0;
}
