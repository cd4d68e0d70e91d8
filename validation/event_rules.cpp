#include "validation/event_rules.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "formulation/evaluate.h"
#include "formulation/route_clock.h"
#include "geometry/clearance.h"

namespace rescueplan::validation {
namespace {

// Appends the breaches of obstacle `o` (in force from `from_s`) by the part of the route flown after it.
void check_new_obstacle(const Instance& world, const Route& route, const RouteClock& clock, const Obstacle& o,
                        std::size_t index, double from_s, const ValidationOptions& opt, ValidationReport& out) {
  const VehicleType& type = *world.type_of_vehicle(route.vehicle);
  if (!o.blocks_kind(type.kind) || clock.end_s() <= from_s) return;
  const geometry::Disc disc{o.center, o.radius_m + world.safety_distance_m()};
  const std::vector<double>& arcs = clock.vertex_arcs();
  const double from_arc = clock.arc_at(from_s);
  std::vector<geometry::Point> rest{clock.point_at(from_arc)};
  for (std::size_t i = 0; i < arcs.size(); ++i)
    if (arcs[i] > from_arc) rest.push_back(route.path[i]);
  std::size_t first = 0;
  // Caught inside when it appeared: the first segment may lead straight out, the shortest way.
  if (rest.size() >= 2 && geometry::distance(rest[0], disc.center) < disc.radius - opt.clearance_tolerance_m) {
    const geometry::Point out_dir = rest[1] - rest[0], radial = rest[0] - disc.center;
    const double len = geometry::distance(rest[0], rest[1]);
    const bool straight_out = geometry::dot(out_dir, radial) >= 0.0 &&
                              std::abs(geometry::cross(out_dir, radial)) <= escape_direction_tolerance * len * (1.0 + geometry::distance(rest[0], disc.center)) &&
                              geometry::distance(rest[1], disc.center) >= disc.radius - opt.clearance_tolerance_m;
    if (straight_out) first = 1;
  }
  for (std::size_t s = first; s + 1 < rest.size(); ++s) {
    const double gap = geometry::segment_clearance(rest[s], rest[s + 1], std::span(&disc, 1));
    if (gap < -opt.clearance_tolerance_m)
      out.violations.push_back({std::string(to_string(ViolationCode::clearance)), route.vehicle,
                                fmt::format("after {:g} s", from_s), -gap,
                                fmt::format("after {:g} s the path comes {:.3f} m inside the safety distance of obstacle {} "
                                            "(in force from {:g} s)",
                                            from_s, -gap, index, from_s)});
  }
}

}  // namespace

ValidationReport validate_with_events(const Instance& scenario, const MissionEvents& events, const Plan& plan,
                                      const ValidationOptions& opt) {
  const EventTimeline tl = timeline_of(scenario, events);
  const Instance world = with_all_tasks(scenario, tl);
  ValidationReport report = validate_plan(world, plan, opt);

  // What the events excuse: a cancelled task nobody serves; a lost vehicle that does not return.
  const auto lost_at = [&](const std::string& vehicle) -> std::optional<double> {
    const auto v = world.vehicle_index(vehicle);
    return v ? tl.lost_s[*v] : std::nullopt;
  };
  std::erase_if(report.violations, [&](const Violation& v) {
    if (has_code(v, ViolationCode::task_missing)) {
      const auto k = world.task_index(v.where);
      return k && tl.cancelled_s[*k].has_value();
    }
    return has_code(v, ViolationCode::path_not_at_base) && v.where == "end" && lost_at(v.vehicle).has_value();
  });

  for (const Route& route : plan.routes) {
    const auto v = world.vehicle_index(route.vehicle);
    if (!v) continue;  // reported already
    const std::optional<RouteClock> clock = RouteClock::of(world, route);
    if (!clock) continue;  // its stops or times are reported already
    const VehicleType& type = *world.type_of_vehicle(route.vehicle);

    for (std::size_t k = scenario.obstacles().size(); k < tl.obstacles.size(); ++k)
      check_new_obstacle(world, route, *clock, tl.obstacles[k], k, tl.obstacle_from_s[k], opt, report);

    if (const auto lost = tl.lost_s[*v]; lost && clock->end_s() > *lost + opt.absolute_tolerance)
      report.violations.push_back({std::string(to_string(ViolationCode::moves_after_loss)), route.vehicle, "times", clock->end_s() - *lost,
                                   fmt::format("{} was lost at {:g} s but its route goes on until {:.1f} s", route.vehicle,
                                               *lost, clock->end_s())});

    // The reduced speed from each speed event on: every later segment by the route's clock.
    const std::vector<double>& arcs = clock->vertex_arcs();
    for (const auto& [from, factor] : tl.speed_factors[*v])
      for (std::size_t i = 1; i < arcs.size(); ++i) {
        const double t0 = clock->time_at_arc(arcs[i - 1]), t1 = clock->time_at_arc(arcs[i]);
        const double length = arcs[i] - arcs[i - 1];
        if (t0 + opt.absolute_tolerance < from || length <= opt.position_tolerance_m) continue;
        const double limit = type.speed_mps * factor;
        if (t1 <= t0 || length / (t1 - t0) > limit * (1.0 + opt.relative_tolerance) + 1e-9) {
          report.violations.push_back({std::string(to_string(ViolationCode::times_invalid)), route.vehicle, fmt::format("segment {}", i - 1),
                                       t1 > t0 ? length / (t1 - t0) - limit : limit,
                                       fmt::format("segment {} after {:g} s is driven at {:.3f} m/s, above the reduced speed {:g} m/s",
                                                   i - 1, from, t1 > t0 ? length / (t1 - t0) : std::numeric_limits<double>::infinity(), limit)});
          break;
        }
      }

    // Arrivals against when each task was known and whether it was still wanted; and a sortie that left the
    // base before a task was known carries no supplies for it (a task that needs none aside), unless its type
    // leaves with its whole payload.
    const std::vector<double> arrivals = evaluate_route(world, route).arrivals_s;
    // When each task's sortie left the base: the end of the dwell where it began (the path's start, or the
    // base stop before it, as the evaluator places its stops; the clock reads either way of writing a dwell).
    std::vector<double> left_base;
    if (const std::optional<StopArcs> stops = stop_arcs(world, route)) {
      double left = clock->time_leaving_arc(0.0);
      for (std::size_t k = 0; k < stops->tasks.size(); ++k) {
        if (stops->tasks[k] == static_cast<std::size_t>(-1))
          left = clock->time_leaving_arc(stops->arc_m[k]);
        else
          left_base.push_back(left);
      }
    }
    for (std::size_t i = 0; i < arrivals.size() && i < route.tasks.size(); ++i) {
      const auto k = world.task_index(route.tasks[i]);
      if (!k) continue;
      if (!type.spare_supplies && world.tasks()[*k].demand_kg > 0.0 && i < left_base.size() && tl.released_s[*k] > left_base[i] + opt.absolute_tolerance &&
          arrivals[i] + opt.absolute_tolerance >= tl.released_s[*k])
        report.violations.push_back({std::string(to_string(ViolationCode::supplies_not_aboard)), route.vehicle, route.tasks[i],
                                     tl.released_s[*k] - left_base[i],
                                     fmt::format("{} became known at {:g} s, after the sortie serving it left the base at {:.1f} s: "
                                                 "its supplies are not aboard ({} does not load spare supplies)",
                                                 route.tasks[i], tl.released_s[*k], left_base[i], type.name)});
      if (arrivals[i] + opt.absolute_tolerance < tl.released_s[*k])
        report.violations.push_back({std::string(to_string(ViolationCode::task_before_release)), route.vehicle, route.tasks[i],
                                     tl.released_s[*k] - arrivals[i],
                                     fmt::format("{} is reached at {:.1f} s, before it was known at {:g} s", route.tasks[i],
                                                 arrivals[i], tl.released_s[*k])});
      if (tl.cancelled_s[*k] && arrivals[i] > *tl.cancelled_s[*k] + opt.absolute_tolerance)
        report.warnings.push_back({"task-cancelled", route.vehicle, route.tasks[i], arrivals[i] - *tl.cancelled_s[*k],
                                   fmt::format("{} is reached at {:.1f} s, after its cancellation at {:g} s", route.tasks[i],
                                               arrivals[i], *tl.cancelled_s[*k])});
    }
  }
  return report;
}

}  // namespace rescueplan::validation
