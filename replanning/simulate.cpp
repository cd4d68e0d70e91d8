#include "replanning/simulate.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <span>

#include "formulation/evaluate.h"
#include "formulation/geometry_profiles.h"
#include "formulation/route_clock.h"
#include "formulation/tolerance.h"
#include "geometry/clearance.h"
#include "pipeline/solve.h"
#include "replanning/fleet_state.h"
#include "replanning/replan.h"
#include "replanning/servable.h"

namespace rescueplan::replanning {
namespace {

// The tasks each id stands for, and whether it still counts at the end.
struct Wanted {
  EventTimeline tl;
  Instance world;
  explicit Wanted(const Instance& scenario, const MissionEvents& events)
      : tl(timeline_of(scenario, events)), world(with_all_tasks(scenario, tl)) {}
  // Counts unless cancelled before `arrival` (a task served before its cancellation was served).
  bool counts(std::size_t k, double arrival) const { return !tl.cancelled_s[k] || arrival <= *tl.cancelled_s[k]; }
};

// The earliest any vehicle could reach `task`, found at `at_s`, from where the fleet stands then: a vehicle
// at the base leaves when it is free, one out on a sortie flies straight home (dropping what it carries)
// and turns around first; then straight to the task, at the speed it has at `at_s`. Only vehicles that can
// carry the task and fly there and back in a straight line within their range, with a sortie left, count.
// A vehicle out whose type loads spare supplies may also fly straight there from where it is, if what its
// sortie has not used carries the task (all it carries dropped, no range spent). Straight lines, an
// optimistic speed and nothing owed at the base make it a floor: no replan from that fleet reaches the task
// sooner. Nothing when no vehicle could. `world` knows every task of the fleet's sorties.
std::optional<double> earliest_reach_from(const Instance& world, const FleetState& fleet, const EventTimeline& tl,
                                          const Task& task, double at_s) {
  std::optional<double> best;
  const auto consider = [&](double there) {
    there = std::max(there, task.release_s);
    if (!best || there < *best) best = there;
  };
  const double out_and_back = 2.0 * geometry::distance(world.base(), task.position);
  for (const VehicleState& s : fleet.vehicles) {
    if (tl.lost_s[s.vehicle] && *tl.lost_s[s.vehicle] <= at_s) continue;
    const VehicleType& type = world.vehicle_types()[world.vehicles()[s.vehicle].type];
    const double speed = type.speed_mps * tl.factor_at(s.vehicle, at_s);
    if (s.out && type.spare_supplies && within_limit(task.demand_kg, type.payload_kg - used_on_open_sortie_kg(world, s)))
      consider(std::max(at_s, s.free_s) + geometry::distance(s.position, task.position) / speed);
    if (!within_limit(task.demand_kg, type.payload_kg) || !within_limit(out_and_back, type.range_m) ||
        s.sorties_begun >= type.sorties)
      continue;
    const double ready = s.out ? at_s + geometry::distance(s.position, world.base()) / speed + type.turnaround_s
                               : std::max(at_s, s.free_s);
    consider(ready + 0.5 * out_and_back / speed);
  }
  return best;
}

}  // namespace

MissionFigures figures_of(const Instance& scenario, const MissionEvents& events, const Plan& plan) {
  const Wanted w(scenario, events);
  MissionFigures f;
  std::set<std::size_t> served;
  for (const Route& r : plan.routes) {
    const RouteMetrics m = evaluate_route(w.world, r);
    f.makespan_s = std::max(f.makespan_s, m.duration_s);
    for (std::size_t i = 0; i < r.tasks.size() && i < m.arrivals_s.size(); ++i) {
      const std::size_t k = *w.world.task_index(r.tasks[i]);
      if (!w.counts(k, m.arrivals_s[i]) || served.count(k)) continue;
      served.insert(k);
      ++f.served;
      f.weighted_latency_s += w.tl.tasks[k].priority * m.arrivals_s[i];
      if (m.arrivals_s[i] > w.tl.tasks[k].deadline_s) ++f.late;
    }
  }
  for (std::size_t k = 0; k < w.tl.tasks.size(); ++k)
    if (!w.tl.cancelled_s[k] && !served.count(k)) ++f.failed;
  return f;
}

MissionFigures without_replanning(const Instance& scenario, const MissionEvents& events, const Plan& plan) {
  const Wanted w(scenario, events);
  MissionFigures f;
  std::set<std::size_t> served;
  for (const Route& r : plan.routes) {
    const auto v = w.world.vehicle_index(r.vehicle);
    const std::optional<RouteClock> clock = RouteClock::of(w.world, r);
    if (!v || !clock) continue;
    const VehicleType& type = *w.world.type_of_vehicle(r.vehicle);
    // How far along its path it gets: to where it is lost, or to where it first meets a new obstacle.
    double reach_arc = clock->length_m();
    if (const auto lost = w.tl.lost_s[*v]) reach_arc = std::min(reach_arc, clock->arc_at(*lost));
    const std::vector<double>& arcs = clock->vertex_arcs();
    for (std::size_t k = scenario.obstacles().size(); k < w.tl.obstacles.size(); ++k) {
      const Obstacle& o = w.tl.obstacles[k];
      if (!o.blocks_kind(type.kind)) continue;
      const geometry::Disc disc{o.center, o.radius_m + scenario.safety_distance_m()};
      const double from = clock->arc_at(w.tl.obstacle_from_s[k]);
      for (std::size_t i = 1; i < arcs.size(); ++i) {
        if (arcs[i] <= from) continue;
        const geometry::Point a = arcs[i - 1] < from ? clock->point_at(from) : r.path[i - 1];
        if (!geometry::segment_is_clear(a, r.path[i], std::span(&disc, 1))) {
          reach_arc = std::min(reach_arc, std::max(from, arcs[i - 1]));
          break;
        }
      }
    }
    const RouteMetrics m = evaluate_route(w.world, r);
    const std::optional<StopArcs> stops = stop_arcs(w.world, r);
    if (!stops) continue;
    std::size_t task_i = 0;
    double last = 0.0;
    for (std::size_t s = 0; s < stops->tasks.size(); ++s) {
      if (stops->tasks[s] == static_cast<std::size_t>(-1)) continue;
      const std::size_t i = task_i++;
      if (stops->arc_m[s] > reach_arc + 1e-9 || i >= m.arrivals_s.size()) continue;
      // Later by each slow-down from its time on.
      double arrival = m.arrivals_s[i];
      for (const auto& [from, factor] : w.tl.speed_factors[*v])
        if (arrival > from) arrival = from + (arrival - from) / factor;
      const std::size_t k = *w.world.task_index(r.tasks[i]);
      if (!w.counts(k, arrival) || served.count(k)) continue;
      served.insert(k);
      ++f.served;
      f.weighted_latency_s += w.tl.tasks[k].priority * arrival;
      if (arrival > w.tl.tasks[k].deadline_s) ++f.late;
      last = std::max(last, arrival);
    }
    f.makespan_s = std::max(f.makespan_s, reach_arc >= clock->length_m() ? m.duration_s : last);
  }
  for (std::size_t k = 0; k < w.tl.tasks.size(); ++k)
    if (!w.tl.cancelled_s[k] && !served.count(k)) ++f.failed;
  return f;
}

Simulation simulate(const Instance& scenario, const MissionEvents& events, const pipeline::SolveOptions& options) {
  Simulation sim;
  sim.plans.push_back(pipeline::solve(scenario, options).plan);
  for (std::size_t i = 0; i < events.size();) {
    const double t = events[i].time_s;
    SimulationStep step;
    step.at_s = t;
    const std::size_t first = i;
    for (; i < events.size() && events[i].time_s == t; ++i) {
      if (!step.events.empty()) step.events += '+';
      step.events += to_string(events[i].type);
    }
    MissionEvents known(events.begin(), events.begin() + static_cast<std::ptrdiff_t>(i));
    step.before = figures_of(scenario, known, sim.plans.back());
    const std::span<const MissionEvent> now(events.data() + first, i - first);
    if (std::any_of(now.begin(), now.end(), [](const MissionEvent& e) {
          return e.type == EventType::new_task || e.type == EventType::vehicle_lost;
        })) {
      // The tasks this step puts in the pool: new ones, and what a lost vehicle had not reached.
      const EventTimeline tl = timeline_of(scenario, known);
      const Instance world = with_all_tasks(scenario, tl);
      const FleetState fleet = fleet_state_at(world, sim.plans.back(), t, tl, "plan");
      const auto floor_of = [&](const Task& task) {
        if (const auto reach = earliest_reach_from(world, fleet, tl, task, t)) sim.earliest_reach_s[task.id] = *reach;
      };
      for (const MissionEvent& e : now) {
        if (e.type == EventType::new_task) floor_of(e.task);
        if (e.type != EventType::vehicle_lost) continue;
        const VehicleState& lost = fleet.vehicles[*scenario.vehicle_index(e.vehicle)];
        for (const auto* ids : {&lost.carried, &lost.later})
          for (const std::string& id : *ids) {
            const std::size_t k = *world.task_index(id);
            if (!tl.cancelled_s[k]) floor_of(world.tasks()[k]);
          }
      }
    }
    const auto started = pipeline::Clock::now();
    Replanned r = replan(scenario, known, sim.plans.back(), t, options, "plan", started);
    step.wall_s = std::chrono::duration<double>(pipeline::Clock::now() - started).count();
    step.kept = r.kept;
    step.after = figures_of(scenario, known, r.plan);
    step.warnings = std::move(r.warnings);
    step.picked_up = std::move(r.picked_up);
    step.handed_over = std::move(r.handed_over);
    sim.plans.push_back(std::move(r.plan));
    sim.steps.push_back(std::move(step));
  }
  sim.executed = sim.plans.back();
  sim.flown = figures_of(scenario, events, sim.executed);
  sim.no_replanning = without_replanning(scenario, events, sim.plans.front());

  // Offline: every event known at 0. Tasks cancelled are not asked for, tasks under an obstacle cannot be
  // served, lost vehicles never take part, slowed ones are slow throughout. A new casualty still cannot be
  // reached before it is found: its event's time is its release, so the baseline bounds what foresight buys,
  // not what serving a casualty before it exists would.
  const EventTimeline tl = timeline_of(scenario, events);
  Instance::Data d = scenario.data();
  d.obstacles = tl.obstacles;
  d.tasks.clear();
  for (std::size_t k = 0; k < tl.tasks.size(); ++k) {
    if (tl.cancelled_s[k]) continue;
    bool free = true;
    for (const Obstacle& o : d.obstacles)
      free = free && geometry::distance(tl.tasks[k].position, o.center) >= o.radius_m + d.safety_distance_m;
    if (!free) continue;
    d.tasks.push_back(tl.tasks[k]);
    d.tasks.back().release_s = std::max(d.tasks.back().release_s, tl.released_s[k]);
  }
  d.vehicle_types.clear();
  for (std::size_t v = 0; v < scenario.vehicles().size(); ++v) {
    if (tl.lost_s[v]) continue;
    VehicleType t = scenario.vehicle_types()[scenario.vehicles()[v].type];
    t.name = scenario.vehicles()[v].name;
    t.count = 1;
    for (const auto& [from, factor] : tl.speed_factors[v]) t.speed_mps = scenario.vehicle_types()[scenario.vehicles()[v].type].speed_mps * factor;
    d.vehicle_types.push_back(std::move(t));
  }
  if (!d.vehicle_types.empty() && !d.tasks.empty()) {
    // Tasks no vehicle could serve at all are left out (they fail), as replanning leaves them out.
    Instance::Data map = d;
    map.tasks.clear();
    const Instance map_instance(std::move(map));
    const GeometryProfiles geometry(map_instance);
    const std::vector<bool> servable = servable_alone(geometry, d.base, d.vehicle_types, d.tasks);
    std::vector<Task> kept;
    for (std::size_t k = 0; k < d.tasks.size(); ++k)
      if (servable[k]) kept.push_back(d.tasks[k]);
    d.tasks = std::move(kept);
  }
  if (!d.vehicle_types.empty() && !d.tasks.empty()) {
    const Instance& offline = sim.offline_scenario.emplace(std::move(d));
    pipeline::SolveOptions o = options;
    o.smoothing = pipeline::Smoothing::none;
    sim.offline_plan = pipeline::solve(offline, o).plan;
    const Plan& p = sim.offline_plan;
    // Timed in its own instance (its vehicles slowed from 0); counted against every task still wanted at
    // the end, as the other two are.
    for (const Route& r : p.routes) {
      const RouteMetrics m = evaluate_route(offline, r);
      sim.offline.makespan_s = std::max(sim.offline.makespan_s, m.duration_s);
      for (std::size_t i = 0; i < m.arrivals_s.size(); ++i) {
        const Task& task = offline.tasks()[*offline.task_index(r.tasks[i])];
        ++sim.offline.served;
        sim.offline.weighted_latency_s += task.priority * m.arrivals_s[i];
        if (const auto it = sim.earliest_reach_s.find(task.id); it != sim.earliest_reach_s.end())
          sim.forced_delay_s += task.priority * std::max(0.0, it->second - m.arrivals_s[i]);
        sim.offline.late += m.arrivals_s[i] > task.deadline_s;
      }
    }
    sim.offline.failed = 0;
    for (std::size_t k = 0; k < tl.tasks.size(); ++k) sim.offline.failed += !tl.cancelled_s[k];
    sim.offline.failed -= sim.offline.served;
  }
  return sim;
}

}  // namespace rescueplan::replanning
