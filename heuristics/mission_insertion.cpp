#include "heuristics/mission_insertion.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

#include "formulation/sortie_cut_search.h"
#include "formulation/sortie_schedule.h"
#include "formulation/tolerance.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Deadlines first (earliest first), then the most critical, then the heaviest (the hardest to pack);
// the index breaks ties so that the order is the same on every platform.
std::vector<std::size_t> insertion_order(const Instance& instance) {
  std::vector<std::size_t> order(instance.num_tasks());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto& tasks = instance.tasks();
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Task& x = tasks[a];
    const Task& y = tasks[b];
    if (x.deadline_s != y.deadline_s) return x.deadline_s < y.deadline_s;
    if (x.priority != y.priority) return x.priority > y.priority;
    if (x.demand_kg != y.demand_kg) return x.demand_kg > y.demand_kg;
    return a < b;
  });
  return order;
}

}  // namespace

MissionInsertion mission_insertion(const Instance& instance, const TravelMatrices& travel, Objective objective) {
  const std::size_t nv = instance.vehicles().size();
  MissionInsertion out;
  out.routes.assign(nv, {});
  // Per vehicle, its route's objective value and duration by its best cut (0 while empty).
  std::vector<double> value(nv, 0.0), duration(nv, 0.0);
  double makespan = 0.0;
  std::vector<std::size_t> candidate;
  // One search per vehicle tried, positions from the last: each candidate shares its route's tasks before
  // the insertion point with the one before, whose labels the search keeps (sortie_cut_search.h).
  SortieCutSearch search;
  SortieSchedule cut;
  for (const std::size_t task : insertion_order(instance)) {
    // (key, vehicle, position, value, duration) of the best insertion that keeps every rule. The key is the
    // objective's growth; under the makespan the resulting makespan comes first.
    std::pair<double, double> best_key{inf, inf};
    std::size_t best_vehicle = nv, best_position = 0;
    double best_value = 0.0, best_duration = 0.0;
    std::vector<bool> tried_empty(instance.vehicle_types().size(), false);
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t k = instance.vehicles()[v].type;
      const VehicleType& type = instance.vehicle_types()[k];
      const std::vector<std::size_t>& route = out.routes[v];
      if (route.empty()) {  // empty vehicles of one type are alike: try the first
        if (tried_empty[k]) continue;
        tried_empty[k] = true;
      }
      if (!within_limit(instance.tasks()[task].demand_kg, type.payload_kg)) continue;
      search.reset(instance, type, travel.of(type.kind), objective);
      for (std::size_t pos = route.size() + 1; pos-- > 0;) {
        candidate.assign(route.begin(), route.end());
        candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(pos), task);
        search.assign(candidate);
        if (!search.best(cut)) continue;
        const double grown = route_objective(cut, objective) - value[v];
        const std::pair<double, double> key =
            objective == Objective::makespan ? std::pair{std::max(makespan, cut.duration_s), grown} : std::pair{grown, cut.duration_s};
        // Positions go from the last; on a tie the earlier position wins, as it did in ascending order.
        if (key < best_key || (key == best_key && best_vehicle == v)) {
          best_key = key;
          best_vehicle = v;
          best_position = pos;
          best_value = route_objective(cut, objective);
          best_duration = cut.duration_s;
        }
      }
    }
    if (best_vehicle == nv) {
      // No route keeps every rule with it: the least added length within payload and range, rules aside.
      ++out.forced;
      double least = inf;
      for (std::size_t v = 0; v < nv; ++v) {
        const VehicleType& type = type_of(instance, v);
        const std::vector<std::size_t>& route = out.routes[v];
        double load = instance.tasks()[task].demand_kg;
        for (std::size_t t : route) load += instance.tasks()[t].demand_kg;
        if (!within_limit(load, type.payload_kg * std::max(type.sorties, 1))) continue;
        for (std::size_t pos = 0; pos <= route.size(); ++pos) {
          const double added = insertion_delta(matrix_of(instance, travel, v), route, pos, task);
          if (added < least) {
            least = added;
            best_vehicle = v;
            best_position = pos;
          }
        }
      }
      if (best_vehicle == nv) best_vehicle = 0;  // heavier than every payload: the reader refuses such tasks
      std::vector<std::size_t>& route = out.routes[best_vehicle];
      route.insert(route.begin() + static_cast<std::ptrdiff_t>(best_position), task);
      const VehicleType& type = type_of(instance, best_vehicle);
      const SortieSchedule s = schedule_sorties(instance, type, matrix_of(instance, travel, best_vehicle), route);
      value[best_vehicle] = route_objective(s, objective);
      duration[best_vehicle] = s.duration_s;
    } else {
      std::vector<std::size_t>& route = out.routes[best_vehicle];
      route.insert(route.begin() + static_cast<std::ptrdiff_t>(best_position), task);
      value[best_vehicle] = best_value;
      duration[best_vehicle] = best_duration;
    }
    makespan = std::max(makespan, duration[best_vehicle]);
  }
  return out;
}

}  // namespace rescueplan::heuristics
