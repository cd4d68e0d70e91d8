// Informed-RRT* legs against exact geodesics on every leg of a scenario (default data/scenarios/paper-15.json),
// then on a fixed sample of the legs of a generated scene with 40 obstacles: all ordered pairs of locations
// (base->task, task->task, task->base) for both vehicle kinds. Legs whose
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

#include "paths/geodesic_legs.h"
#include "formulation/geometry_profiles.h"
#include "formulation/load_instance.h"
#include "formulation/scenario_generator.h"
#include "geometry/obstacle_field.h"
#include "geometry/shortest_paths.h"
#include "paths/rrt_legs.h"

namespace {

using rescueplan::Instance;
using rescueplan::VehicleKind;
using rescueplan::paths::LegStatus;
using rescueplan::paths::RrtLegs;
using rescueplan::paths::RrtOptions;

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
  std::vector<double> gaps, times, iterations, before, points_before, points_after;
  std::size_t solved = 0;
  const auto started = std::chrono::steady_clock::now();
  for (const Leg& leg : blocked) {
    const auto result = legs.plan(leg.kind, leg.from, leg.to);
    times.push_back(result.report.planning_time_s);
    iterations.push_back(static_cast<double>(result.report.iterations));
    if (result.report.status != LegStatus::solved) continue;
    ++solved;
    gaps.push_back(result.report.gap_percent);
    points_before.push_back(static_cast<double>(result.report.rrt_waypoints));
    points_after.push_back(static_cast<double>(result.report.waypoints));
    before.push_back(100.0 * (result.report.rrt_length_m - result.report.geodesic_length_m) /
                     result.report.geodesic_length_m);
  }
  const double total = seconds_since(started);
  fmt::print("| {} | {} of {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.1f} -> {:.1f} | {:.0f} | {:.3f} | {:.1f} |\n",
             budget, solved, blocked.size(), mean(before), mean(gaps), percentile(gaps, 0.5), percentile(gaps, 0.9),
             gaps.empty() ? NAN : *std::max_element(gaps.begin(), gaps.end()), mean(points_before), mean(points_after),
             mean(iterations), mean(times), total);
}

// All blocked legs of `instance`, or every k-th of them when there are more than `max_legs` (a fixed sample).
void bench_scene(const std::string& title, const Instance& instance, std::uint64_t seed, std::size_t max_legs) {
  std::vector<Leg> all_blocked;
  std::size_t straight = 0;
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground}) {
    const rescueplan::geometry::ObstacleField field(instance.blocking_discs(kind));
    for (std::size_t i = 0; i <= instance.num_tasks(); ++i)
      for (std::size_t j = 0; j <= instance.num_tasks(); ++j) {
        if (i == j) continue;
        if (field.is_clear(instance.location(i), instance.location(j)))
          ++straight;
        else
          all_blocked.push_back({kind, i, j});
      }
  }
  std::vector<Leg> blocked;
  const std::size_t step = (all_blocked.size() + max_legs - 1) / max_legs;
  for (std::size_t k = 0; k < all_blocked.size(); k += std::max<std::size_t>(step, 1)) blocked.push_back(all_blocked[k]);
  fmt::print("## {} ({} tasks, {} obstacles), seed {}\n\n", title, instance.num_tasks(), instance.obstacles().size(),
             seed);
  fmt::print("{} ordered legs (both kinds): {} straight (clear, returned without planning), {} blocked; {} measured{}\n\n",
             straight + all_blocked.size(), straight, all_blocked.size(), blocked.size(),
             blocked.size() < all_blocked.size() ? fmt::format(" (every {}th)", step) : std::string(" (all)"));

  // The exact geodesic for the same legs: graph build, then each leg as geodesic_legs() returns it (the
  // geodesic's arcs written as a clearance-safe polyline, so slightly longer than the exact length).
  auto t = std::chrono::steady_clock::now();
  const rescueplan::geometry::ShortestPaths air(instance.blocking_discs(VehicleKind::air)),
      ground(instance.blocking_discs(VehicleKind::ground));
  const double build_s = seconds_since(t);
  const rescueplan::GeometryProfiles profiles(instance);
  const auto exact = rescueplan::paths::geodesic_legs(instance, profiles);
  std::vector<double> exact_times, polyline_gaps;
  for (const Leg& leg : blocked) {
    t = std::chrono::steady_clock::now();
    const auto polyline = exact->leg(leg.kind, leg.from, leg.to);
    exact_times.push_back(seconds_since(t));
    const double geodesic =
        (leg.kind == VehicleKind::air ? air : ground).distance(instance.location(leg.from), instance.location(leg.to)).value();
    polyline_gaps.push_back(100.0 * (rescueplan::geometry::length(polyline) - geodesic) / geodesic);
  }
  fmt::print(
      "exact geodesic: graphs for both kinds {:.3f} ms, per measured leg mean {:.3f} ms (max {:.3f} ms); its sampled "
      "polyline (geodesic_legs) is {:.3f} % above the exact length on average (max {:.3f} %)\n\n",
      1e3 * build_s, 1e3 * mean(exact_times), 1e3 * *std::max_element(exact_times.begin(), exact_times.end()),
      mean(polyline_gaps), *std::max_element(polyline_gaps.begin(), polyline_gaps.end()));

  fmt::print(
      "| budget per leg | solved | gap before post-processing, mean % | gap mean % | gap median % | gap p90 % | gap max % "
      "| waypoints before -> after, mean | iterations mean | time per leg s | total s |\n");
  fmt::print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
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
  fmt::print("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "data/scenarios/paper-15.json";
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  bench_scene(file, rescueplan::load_instance(file), seed, 1000);

  // A cluttered scene of the same setup: the generator with 40 obstacles (seed 1), a fixed sample of legs.
  rescueplan::GeneratorOptions cluttered;
  cluttered.obstacles = 40;
  cluttered.seed = 1;
  bench_scene("generated, 40 obstacles (generator seed 1)", rescueplan::generate_scenario(cluttered), seed, 40);
  return 0;
}
