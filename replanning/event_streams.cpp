#include "replanning/event_streams.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "formulation/route_clock.h"

namespace rescueplan::replanning {
namespace {

bool free_at(const Instance& scenario, const std::vector<Obstacle>& extra, geometry::Point p) {
  if (!scenario.bounds().contains(p)) return false;
  const auto outside = [&](const Obstacle& o) { return geometry::distance(p, o.center) >= o.radius_m + scenario.safety_distance_m(); };
  return std::all_of(scenario.obstacles().begin(), scenario.obstacles().end(), outside) &&
         std::all_of(extra.begin(), extra.end(), outside);
}

}  // namespace

MissionEvents random_event_stream(const Instance& scenario, const Plan& plan, Rng& rng, const EventStreamOptions& options) {
  MissionEvents events;
  const double horizon = std::max(plan.summary.makespan_s, 1.0);
  std::vector<const Route*> flying;
  for (const Route& r : plan.routes)
    if (!r.tasks.empty()) flying.push_back(&r);
  std::vector<Obstacle> collapses;

  if (options.collapse && !flying.empty()) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Route& r = *flying[rng.below(static_cast<int>(flying.size()))];
      const auto clock = RouteClock::of(scenario, r);
      if (!clock) break;
      const double t = rng.uniform(0.1, 0.4) * std::min(horizon, clock->end_s());
      // Ahead of the vehicle: where it would be a little later.
      const double ahead = clock->arc_at(t) + rng.uniform(0.1, 0.3) * (clock->length_m() - clock->arc_at(t));
      Obstacle o{clock->point_at(ahead), rng.uniform(150.0, 300.0), Blocks::all};
      const double reach = o.radius_m + scenario.safety_distance_m();
      bool clear = geometry::distance(o.center, scenario.base()) >= reach + 1.0 && scenario.bounds().contains(o.center);
      for (const Task& task : scenario.tasks()) clear = clear && geometry::distance(task.position, o.center) >= reach + 1.0;
      if (!clear) continue;
      MissionEvent e;
      e.time_s = t;
      e.type = EventType::obstacle;
      e.obstacle = o;
      events.push_back(e);
      collapses.push_back(o);
      break;
    }
  }

  double min_payload = 0.0;
  for (const VehicleType& t : scenario.vehicle_types())
    if (t.count > 0) min_payload = min_payload == 0.0 ? t.payload_kg : std::min(min_payload, t.payload_kg);
  for (int k = 0; k < options.new_tasks; ++k) {
    MissionEvent e;
    e.type = EventType::new_task;
    e.time_s = rng.uniform(0.05, 0.6) * horizon;
    // Clear of the collapse whatever their order in time: a task under it would be refused after it.
    const std::vector<Obstacle>& in_force = collapses;
    e.task.demand_kg = std::round(rng.uniform(0.2, 0.5) * min_payload * 10.0) / 10.0;
    // Within reach: there and back in a straight line within 70 % of the longest range of a vehicle that
    // carries it, so that detours around obstacles leave it servable.
    double reach = 0.0;
    for (const VehicleType& t : scenario.vehicle_types())
      if (t.count > 0 && t.payload_kg >= e.task.demand_kg) reach = std::max(reach, 0.35 * t.range_m);
    geometry::Point p;
    int attempts = 0;
    do {
      p = {rng.uniform(scenario.bounds().min.x, scenario.bounds().max.x), rng.uniform(scenario.bounds().min.y, scenario.bounds().max.y)};
    } while ((!free_at(scenario, in_force, p) || geometry::distance(p, scenario.base()) > reach) && ++attempts < 10000);
    if (attempts >= 10000) continue;
    e.task.id = fmt::format("new-{}", k + 1);
    e.task.position = p;
    const double priorities[] = {9.0, 3.0, 1.0};
    e.task.priority = priorities[rng.below(3)];
    if (e.task.priority == 9.0) e.task.deadline_s = std::round(e.time_s + rng.uniform(0.5, 1.0) * horizon);
    e.task_id = e.task.id;
    events.push_back(e);
  }

  if (options.lost_vehicle && !flying.empty()) {
    const Route& r = *flying[rng.below(static_cast<int>(flying.size()))];
    const auto clock = RouteClock::of(scenario, r);
    if (clock) {
      MissionEvent e;
      e.type = EventType::vehicle_lost;
      e.vehicle = r.vehicle;
      e.time_s = clock->start_s() + rng.uniform(0.2, 0.6) * (clock->end_s() - clock->start_s());
      events.push_back(e);
    }
  }
  std::stable_sort(events.begin(), events.end(), [](const MissionEvent& a, const MissionEvent& b) { return a.time_s < b.time_s; });
  // Whole milliseconds: the stream reads back exactly from its JSON.
  for (MissionEvent& e : events) e.time_s = std::round(e.time_s * 1000.0) / 1000.0;
  return events;
}

}  // namespace rescueplan::replanning
