#include "heuristics/kmeans_allocation.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "formulation/route_cost.h"
#include "formulation/tolerance.h"
#include "heuristics/kmeans.h"
#include "heuristics/repair.h"
#include "heuristics/solve_result.h"

namespace rescueplan::heuristics {
namespace {

// Nearest-neighbour order from the base by matrix m (ties: the lower task index).
std::vector<std::size_t> nearest_neighbour_order(const DistanceMatrix& m, std::vector<std::size_t> tasks) {
  std::vector<std::size_t> route;
  std::size_t at = 0;
  while (!tasks.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < tasks.size(); ++i)
      if (m(at, tasks[i] + 1) < m(at, tasks[best] + 1)) best = i;
    route.push_back(tasks[best]);
    at = tasks[best] + 1;
    tasks.erase(tasks.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return route;
}

}  // namespace

std::string KMeansOptions::invalid_reason() const {
  if (max_iterations < 1) return fmt::format("max_iterations must be >= 1, got {}", max_iterations);
  return "";
}

void KMeansOptions::record(MethodRecord& method) const {
  if (seed >= 0) set_method(method, "seed", seed);
  set_method(method, "kmeans.max_iterations", std::int64_t{max_iterations});
  set_method(method, "kmeans.repair", repair);
}

SolveResult allocate_kmeans(const Instance& instance, const TravelMatrices& travel, const KMeansOptions& options, Rng& rng) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("k-means: " + why);
  const auto start = std::chrono::steady_clock::now();
  const std::size_t num_vehicles = instance.vehicles().size();
  Routes routes(num_vehicles);

  std::vector<Point> points;
  for (const Task& t : instance.tasks()) points.push_back(t.position);
  const Clustering clustering = kmeans_plus_plus(points, num_vehicles, options.max_iterations, rng);
  std::vector<std::vector<std::size_t>> clusters(clustering.centers.size());
  std::vector<double> demand(clustering.centers.size(), 0.0);
  for (std::size_t t = 0; t < clustering.label.size(); ++t) {
    clusters[clustering.label[t]].push_back(t);
    demand[clustering.label[t]] += instance.tasks()[t].demand_kg;
  }
  std::vector<std::size_t> by_demand(clusters.size());
  std::iota(by_demand.begin(), by_demand.end(), std::size_t{0});
  std::stable_sort(by_demand.begin(), by_demand.end(), [&](std::size_t a, std::size_t b) { return demand[a] > demand[b]; });

  std::vector<bool> used(num_vehicles, false);
  const bool mission = instance.has_multiple_sorties() || instance.has_deadlines();
  for (std::size_t c : by_demand) {
    std::size_t chosen = num_vehicles;
    double chosen_payload = 0.0, chosen_length = 0.0;
    std::vector<std::size_t> chosen_route;
    // The smallest payload that serves the whole cluster, then the shortest route.
    for (std::size_t v = 0; v < num_vehicles; ++v) {
      if (used[v]) continue;
      const VehicleType& type = type_of(instance, v);
      // With several sorties or deadlines a cluster fits when some cut of its route keeps every rule.
      if (!mission && !within_limit(demand[c], type.payload_kg)) continue;
      std::vector<std::size_t> route = nearest_neighbour_order(matrix_of(instance, travel, v), clusters[c]);
      const double length = route_length(matrix_of(instance, travel, v), route);
      if (mission ? !route_fits(instance, travel, v, route) : !within_limit(length, type.range_m)) continue;
      if (chosen == num_vehicles || type.payload_kg < chosen_payload ||
          (type.payload_kg == chosen_payload && length < chosen_length)) {
        chosen = v;
        chosen_payload = type.payload_kg;
        chosen_length = length;
        chosen_route = std::move(route);
      }
    }
    if (chosen == num_vehicles) {
      // None serves it whole: the largest payload (then range) left; the repair pass fixes what it can.
      for (std::size_t v = 0; v < num_vehicles; ++v) {
        if (used[v]) continue;
        const VehicleType& type = type_of(instance, v);
        if (chosen == num_vehicles || type.payload_kg > type_of(instance, chosen).payload_kg ||
            (type.payload_kg == type_of(instance, chosen).payload_kg && type.range_m > type_of(instance, chosen).range_m))
          chosen = v;
      }
      chosen_route = nearest_neighbour_order(matrix_of(instance, travel, chosen), clusters[c]);
    }
    used[chosen] = true;
    routes[chosen] = std::move(chosen_route);
  }

  std::string context;
  if (!all_routes_fit(instance, travel, routes)) {
    const bool repaired = options.repair && repair_routes(instance, travel, routes);
    if (!repaired) context = options.repair ? "k-means: the repair pass could not fit every task" : "k-means without repair";
  }

  MethodRecord method{{"allocation", std::string("kmeans")}};
  options.record(method);
  set_method(method, "kmeans.clusters", static_cast<std::int64_t>(clustering.centers.size()));
  set_method(method, "kmeans.iterations_run", std::int64_t{clustering.iterations});
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return make_solve_result(instance, travel, std::move(routes), std::move(method), runtime, context);
}

}  // namespace rescueplan::heuristics
