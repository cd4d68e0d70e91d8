#include "heuristics/random_allocation.h"

#include <chrono>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "formulation/route_cost.h"
#include "formulation/tolerance.h"
#include "heuristics/solve_result.h"

namespace rescueplan::heuristics {

std::string RandomOptions::invalid_reason() const { return ""; }

void RandomOptions::record(MethodRecord& method) const {
  if (seed >= 0) set_method(method, "seed", seed);
}

SolveResult allocate_random(const Instance& instance, const TravelMatrices& travel, const RandomOptions& options, Rng& rng) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("random: " + why);
  const auto start = std::chrono::steady_clock::now();
  const std::size_t num_vehicles = instance.vehicles().size();
  Routes routes(num_vehicles);
  std::vector<double> load(num_vehicles, 0.0), length(num_vehicles, 0.0);

  std::vector<std::size_t> order(instance.num_tasks());
  std::iota(order.begin(), order.end(), std::size_t{0});
  rng.shuffle(order);

  std::string context;
  std::vector<std::size_t> carriers, in_range, extended;
  const bool mission = instance.has_multiple_sorties() || instance.has_deadlines();
  for (std::size_t task : order) {
    const double demand = instance.tasks()[task].demand_kg;
    carriers.clear();
    in_range.clear();
    std::size_t most_room = 0;
    for (std::size_t v = 0; v < num_vehicles; ++v) {
      const VehicleType& type = type_of(instance, v);
      if (type.payload_kg - load[v] > type_of(instance, most_room).payload_kg - load[most_room]) most_room = v;
      if (mission) {
        // Several sorties or deadlines: whether some cut of the longer route keeps every rule.
        if (!within_limit(demand, type.payload_kg)) continue;
        carriers.push_back(v);
        extended.assign(routes[v].begin(), routes[v].end());
        extended.push_back(task);
        if (route_fits(instance, travel, v, extended)) in_range.push_back(v);
        continue;
      }
      if (!within_limit(load[v] + demand, type.payload_kg)) continue;
      carriers.push_back(v);
      const double added = insertion_delta(matrix_of(instance, travel, v), routes[v], routes[v].size(), task);
      if (within_limit(length[v] + added, type.range_m)) in_range.push_back(v);
    }
    std::size_t v = most_room;
    if (!in_range.empty()) {
      v = in_range[rng.below(static_cast<std::uint64_t>(in_range.size()))];
    } else if (!carriers.empty()) {
      v = carriers[rng.below(static_cast<std::uint64_t>(carriers.size()))];
      if (context.empty())
        context = fmt::format("task {}: no vehicle able to carry it has the range left", instance.tasks()[task].id);
    } else if (context.empty()) {
      context = fmt::format("task {} ({:g} kg): no vehicle has the payload left", instance.tasks()[task].id, demand);
    }
    length[v] += insertion_delta(matrix_of(instance, travel, v), routes[v], routes[v].size(), task);
    load[v] += demand;
    routes[v].push_back(task);
  }

  MethodRecord method{{"allocation", std::string("random")}};
  options.record(method);
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return make_solve_result(instance, travel, std::move(routes), std::move(method), runtime, context);
}

}  // namespace rescueplan::heuristics
