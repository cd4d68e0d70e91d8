#include "replanning/pickups.h"

#include <algorithm>
#include <numeric>
#include <optional>

#include "formulation/tolerance.h"
#include "replanning/servable.h"

namespace rescueplan::replanning {
namespace {

// The out vehicle's flight with `task` added to what it has aboard, when it is allowed (pickups.h); the
// task's arrival and the flight's cost to the tasks aboard (priority x delay).
struct Pickup {
  std::vector<Task> aboard;
  double arrival_s = 0.0;
  double cost_s = 0.0;
};

// What needs no flight: the spare supplies carry the task and some way leads there.
bool can_take(const OutVehicle& v, const Task& task) {
  return within_limit(task.demand_kg, v.spare_kg) && v.geometry->paths().distance(v.leg.from, task.position).has_value();
}

// Its flight without a pick-up: what it carries, in the order a replan would choose.
CarriedFlight flight_without(const OutVehicle& v, Objective objective) {
  return fly_carried(*v.geometry, v.leg, v.aboard, carried_order(*v.geometry, v.leg, v.aboard, objective));
}

// The pick-up of `task` (can_take) against `before`, its flight without it; nothing when it breaks the range
// left or makes a task late that was on time.
std::optional<Pickup> price_pickup(const OutVehicle& v, const CarriedFlight& before, const Task& task, Objective objective) {
  Pickup p{v.aboard, 0.0, 0.0};
  p.aboard.push_back(task);
  const std::vector<std::size_t> order = carried_order(*v.geometry, v.leg, p.aboard, objective);
  const CarriedFlight after = fly_carried(*v.geometry, v.leg, p.aboard, order);
  if (!within_limit(after.length_m, v.leg.range_left_m)) return std::nullopt;
  for (std::size_t k = 0; k < v.aboard.size(); ++k) {
    const Task& t = v.aboard[k];
    if (within_limit(before.arrival_s[k], t.deadline_s) && !within_limit(after.arrival_s[k], t.deadline_s)) return std::nullopt;
    p.cost_s += t.priority * std::max(0.0, after.arrival_s[k] - before.arrival_s[k]);
  }
  p.arrival_s = after.arrival_s.back();
  // Kept in the order carried_order chose, so that the replan flies what was priced here.
  std::vector<Task> ordered;
  for (std::size_t k : order) ordered.push_back(p.aboard[k]);
  p.aboard = std::move(ordered);
  return p;
}

}  // namespace

std::vector<Pickups> choose_pickups(const std::vector<OutVehicle>& out, const std::vector<Task>& pool,
                                    const GeometryProfiles& map, geometry::Point base,
                                    const std::vector<VehicleType>& ready, Objective objective) {
  std::vector<Pickups> taken(out.size());
  if (out.empty()) return taken;
  std::vector<OutVehicle> state = out;
  // Per vehicle, its flight without a pick-up: the same for every task until it takes one.
  std::vector<std::optional<CarriedFlight>> before(out.size());
  std::vector<std::size_t> by_priority(pool.size());
  std::iota(by_priority.begin(), by_priority.end(), std::size_t{0});
  std::stable_sort(by_priority.begin(), by_priority.end(),
                   [&](std::size_t a, std::size_t b) { return pool[a].priority > pool[b].priority; });
  for (std::size_t k : by_priority) {
    const Task& task = pool[k];
    const std::optional<double> from_base = earliest_arrival_alone(map, base, ready, task);
    std::optional<std::size_t> best;
    std::optional<Pickup> best_pickup;
    for (std::size_t v = 0; v < state.size(); ++v) {
      if (!can_take(state[v], task)) continue;
      if (!before[v]) before[v] = flight_without(state[v], objective);
      std::optional<Pickup> p = price_pickup(state[v], *before[v], task, objective);
      if (!p || (from_base && !(p->arrival_s < *from_base))) continue;
      // Under weighted latency the task's gain against the base's earliest reach (which no busy fleet beats)
      // must outweigh the delay to what the vehicle carries.
      if (objective == Objective::latency && from_base && !(task.priority * (*from_base - p->arrival_s) > p->cost_s)) continue;
      if (!best_pickup || p->arrival_s < best_pickup->arrival_s) best = v, best_pickup = std::move(p);
    }
    if (!best) continue;
    state[*best].aboard = std::move(best_pickup->aboard);
    state[*best].spare_kg -= task.demand_kg;
    before[*best].reset();
    taken[*best].taken.push_back(task.id);
  }
  for (std::size_t v = 0; v < state.size(); ++v)
    if (!taken[v].taken.empty())
      for (const Task& t : state[v].aboard) taken[v].aboard.push_back(t.id);
  return taken;
}

}  // namespace rescueplan::replanning
