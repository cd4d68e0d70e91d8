#include "replanning/replan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <tuple>

#include "formulation/evaluate.h"
#include "formulation/geometry_profiles.h"
#include "formulation/input_error.h"
#include "formulation/route_clock.h"
#include "formulation/tolerance.h"
#include "geometry/sampling.h"
#include "pipeline/plan_status.h"
#include "pipeline/solve.h"
#include "replanning/carried_order.h"
#include "replanning/fleet_state.h"
#include "replanning/pickups.h"
#include "replanning/remaining_solve.h"
#include "replanning/servable.h"
#include "validation/event_rules.h"

namespace rescueplan::replanning {
namespace {

// A path being continued point by point, with the time of each point. A dwell (service, turnaround, waiting
// at the base until ready) is a zero-length segment: the point again, at the dwell's end, before the path
// moves on. (Carried into the next segment, the vehicle would creep away during its turnaround, and a
// replan then would find it out on its next sortie with the turnaround skipped.)
class TimedPath {
 public:
  TimedPath(geometry::Polyline points, std::vector<double> times)
      : points_(std::move(points)), times_(std::move(times)), clock_(times_.empty() ? 0.0 : times_.back()) {}
  bool empty() const { return points_.empty(); }
  void start(geometry::Point p, double t) {
    points_.push_back(p);
    times_.push_back(t);
    clock_ = t;
  }
  // Follows `leg` (its first point is where the path is) at `speed`, after the dwell pending there.
  void follow(const geometry::Polyline& leg, double speed) {
    if (!times_.empty() && clock_ > times_.back()) {
      points_.push_back(points_.back());
      times_.push_back(clock_);
    }
    for (std::size_t i = 1; i < leg.size(); ++i) {
      const double length = geometry::distance(points_.back(), leg[i]);
      if (length == 0.0) continue;
      clock_ += length / speed;
      points_.push_back(leg[i]);
      times_.push_back(clock_);
    }
  }
  void wait_until(double t) { clock_ = std::max(clock_, t); }
  // Reaches the last point no earlier than t (a task's release): the segment into it holds the wait.
  void arrive_no_earlier_than(double t) {
    if (times_.empty() || times_.back() >= t) return;
    times_.back() = clock_ = t;
  }
  void dwell(double s) { clock_ += s; }
  double clock() const { return clock_; }
  void set_clock(double t) { clock_ = t; }
  geometry::Point at() const { return points_.back(); }
  geometry::Polyline& points() { return points_; }
  std::vector<double>& times() { return times_; }

 private:
  geometry::Polyline points_;
  std::vector<double> times_;
  double clock_ = 0.0;
};

// The point just outside disc `d` nearest to p (p inside it): the shortest way out.
geometry::Point way_out(geometry::Point p, const geometry::Disc& d) {
  geometry::Point dir = p - d.center;
  double len = geometry::distance(p, d.center);
  if (len == 0.0) dir = {1.0, 0.0}, len = 1.0;
  const double r = d.radius * (1.0 + 1e-9) + 1e-6;
  return {d.center.x + dir.x / len * r, d.center.y + dir.y / len * r};
}

// How far the path has flown since it last left the base: what the sortie it is out on has used of its range.
double sortie_flown_m(const geometry::Polyline& path, geometry::Point base) {
  double m = 0.0;
  for (std::size_t i = path.size(); i-- > 1;) {
    if (geometry::distance(path[i], base) <= stop_tolerance_m) break;
    m += geometry::distance(path[i - 1], path[i]);
  }
  return m;
}

bool inside_any(const Instance& world, geometry::Point p) {
  for (const Obstacle& o : world.obstacles())
    if (geometry::distance(p, o.center) < o.radius_m + world.safety_distance_m()) return true;
  return !world.bounds().contains(p);
}

// The plan as it was flown up to T under the events known by then, where it did not foresee them: a vehicle
// slowed by a factor reached each point later (every time after the event stretched by it, services
// included, which is conservative), so it is further back along its path at T than the plan says.
Plan as_flown(const Instance& world, const EventTimeline& tl, Plan plan, double at_s) {
  for (Route& route : plan.routes) {
    const auto v = world.vehicle_index(route.vehicle);
    if (!v || tl.speed_factors[*v].empty()) continue;
    const std::optional<RouteClock> clock = RouteClock::of(world, route);
    if (!clock) continue;  // fleet_state_at says why
    const VehicleType& type = *world.type_of_vehicle(route.vehicle);
    const std::vector<double>& arcs = clock->vertex_arcs();
    std::vector<double> times;
    for (double a : arcs) times.push_back(clock->time_at_arc(a));
    bool foreseen = true;
    for (const auto& [from, factor] : tl.speed_factors[*v])
      for (std::size_t i = 1; i < arcs.size() && from <= at_s; ++i)
        if (times[i - 1] >= from && times[i] > times[i - 1] &&
            (arcs[i] - arcs[i - 1]) / (times[i] - times[i - 1]) > type.speed_mps * factor * (1.0 + 1e-9))
          foreseen = false;
    if (foreseen) continue;
    for (double& t : times)
      for (const auto& [from, factor] : tl.speed_factors[*v])
        if (from <= at_s && t > from) t = from + (t - from) / factor;
    route.times = std::move(times);
  }
  return plan;
}

}  // namespace

double plan_objective(const Plan& plan, Objective objective) {
  switch (objective) {
    case Objective::makespan: return plan.summary.makespan_s;
    case Objective::distance: return plan.summary.total_distance_m;
    case Objective::latency: return plan.summary.weighted_latency_s.value_or(0.0);
  }
  return plan.summary.makespan_s;
}

Replanned replan(const Instance& scenario, const MissionEvents& all_events, const Plan& plan, double at_s,
                 const pipeline::SolveOptions& options, const std::string& source, pipeline::Clock::time_point started) {
  if (scenario.fixed_distances()) throw std::invalid_argument("replanning needs a scenario with a map, not fixed distances");
  MissionEvents events;
  for (const MissionEvent& e : all_events)
    if (e.time_s <= at_s) events.push_back(e);
  const EventTimeline tl = timeline_of(scenario, events);
  const Instance tasks_world = with_all_tasks(scenario, tl);  // the plan's names; scenario obstacles
  const Plan flown = as_flown(tasks_world, tl, plan, at_s);  // the fleet state points into it
  const FleetState fleet = fleet_state_at(tasks_world, flown, at_s, tl, source);

  Replanned out;
  // The map at T: for the continuations' paths (tasks are irrelevant to them).
  Instance::Data map_data = scenario.data();
  map_data.tasks.clear();
  map_data.obstacles = tl.obstacles;
  const Instance map(std::move(map_data));
  const GeometryProfiles map_geometry(map);

  // Which tasks are still wanted, and which of them lie where no vehicle may go any more.
  const std::set<std::string> reached(fleet.reached.begin(), fleet.reached.end());
  std::set<std::string> covered;
  for (std::size_t k = 0; k < tl.tasks.size(); ++k)
    if (!tl.cancelled_s[k] && !reached.count(tl.tasks[k].id) && inside_any(map, tl.tasks[k].position))
      covered.insert(tl.tasks[k].id);
  for (const std::string& id : covered) {
    out.failed.push_back(id);
    out.warnings.push_back(fmt::format("{} lies inside an obstacle in force at {:g} s: no vehicle can reach it", id, at_s));
  }
  const auto wanted = [&](const std::string& id) {
    const std::size_t k = *tasks_world.task_index(id);
    return !tl.cancelled_s[k] && !covered.count(id);
  };

  // One replan: each out vehicle finishes its sortie with what it carries but `handed_over`, which joins
  // the remaining problem, and serves what `pickups` gives it from its spare supplies. With `probe`, lists
  // the carried tasks worth trying to hand over and the pick-ups worth trying, before its own solve, whose
  // options `attempt_options` gives then (the time split depends on what the probe found).
  struct CarriedArrival {
    std::size_t vehicle;
    std::string task;
    double arrival_s;
  };
  struct PickupPlan {
    std::map<std::size_t, std::vector<std::string>> aboard;  // per vehicle taking any: what it serves, in order
    std::set<std::string> taken;                              // the pool's tasks they take
  };
  struct Probe {
    std::vector<std::string> candidates;
    PickupPlan pickups;
  };
  const auto attempt = [&](const std::set<std::string>& handed_over, const PickupPlan& pickups,
                           const std::function<pipeline::SolveOptions()>& attempt_options, Probe* probe) {
    Replanned a;
    std::vector<CarriedArrival> carried_arrivals;
    // Each vehicle's route so far, continued to the end of the sortie it is out on.
    std::vector<std::optional<TimedPath>> paths(fleet.vehicles.size());
    std::vector<std::vector<std::vector<std::string>>> sorties(fleet.vehicles.size());
    std::vector<double> ready(fleet.vehicles.size(), 0.0);
    std::vector<int> sorties_left(fleet.vehicles.size(), 0);
    std::vector<std::string> pool_ids;
    std::vector<std::string> notes(fleet.vehicles.size());
    std::vector<OutVehicle> spare_out;  // the probe's: out vehicles with spare supplies
    std::set<std::string> picked;       // pool tasks an out vehicle serves from its spare supplies
    for (const VehicleState& s : fleet.vehicles) {
      const Vehicle& vehicle = scenario.vehicles()[s.vehicle];
      const VehicleType& type = scenario.vehicle_types()[vehicle.type];
      const bool lost = tl.lost_s[s.vehicle].has_value();
      const double speed = type.speed_mps * tl.factor_at(s.vehicle, at_s);
      sorties[s.vehicle] = s.sorties;
      for (const std::string& id : s.later)
        if (wanted(id)) pool_ids.push_back(id);
      if (!s.flown.empty()) paths[s.vehicle].emplace(s.flown, s.flown_times);
      if (lost) {
        for (const std::string& id : s.carried)
          if (wanted(id)) pool_ids.push_back(id);
        continue;
      }
      if (s.out) {
        TimedPath& p = *paths[s.vehicle];
        p.set_clock(s.free_s);
        const KindGeometry& geometry = map_geometry.of(type.kind);
        // Caught inside an obstacle that has just appeared: straight out first.
        for (const geometry::Disc& d : map.blocking_discs(type.kind))
          if (geometry::distance(p.at(), d.center) < d.radius) {
            p.follow({p.at(), way_out(p.at(), d)}, speed);
            a.warnings.push_back(fmt::format("{} was inside an obstacle at {:g} s and leaves it straight out", vehicle.name, at_s));
            notes[s.vehicle] = fmt::format("left an obstacle straight out at {:g} s", at_s);
          }
        // What it carries and can still reach, in the best order under the objective (carried_order.h).
        std::vector<Task> aboard;
        for (const std::string& id : s.carried) {
          if (!wanted(id)) continue;
          if (handed_over.count(id)) {
            pool_ids.push_back(id);
            notes[s.vehicle] += (notes[s.vehicle].empty() ? "" : "; ") + fmt::format("hands {} over at {:g} s", id, at_s);
            continue;
          }
          const Task& task = tasks_world.tasks()[*tasks_world.task_index(id)];
          if (!geometry.paths().distance(p.at(), task.position)) {
            a.failed.push_back(id);
            a.warnings.push_back(fmt::format("{} can no longer reach {} from where it is", vehicle.name, id));
            continue;
          }
          aboard.push_back(task);
        }
        const CarriedLeg from_here{p.at(), p.clock(), scenario.base(), speed, type.range_m - sortie_flown_m(p.points(), scenario.base())};
        if (probe && type.spare_supplies) {
          // What its sortie has not used: its payload less the tasks reached on it and those it will serve
          // (a cancelled or handed-over task's supplies stay aboard, spare).
          double used = used_on_open_sortie_kg(tasks_world, s);
          for (const Task& t : aboard) used += t.demand_kg;
          spare_out.push_back({s.vehicle, &geometry, from_here, aboard, type.payload_kg - used});
        }
        std::vector<std::size_t> order;
        if (const auto given = pickups.aboard.find(s.vehicle); given != pickups.aboard.end()) {
          // The order the pick-ups were priced in, less what this replan hands over.
          std::set<std::string> carried;
          for (const Task& t : aboard) carried.insert(t.id);
          aboard.clear();
          for (const std::string& id : given->second) {
            const Task& task = tasks_world.tasks()[*tasks_world.task_index(id)];
            if (carried.count(id)) {
              aboard.push_back(task);
            } else if (pickups.taken.count(id) && geometry.paths().distance(p.at(), task.position)) {
              aboard.push_back(task);
              picked.insert(id);
              notes[s.vehicle] += (notes[s.vehicle].empty() ? "" : "; ") + fmt::format("serves {} from its spare supplies from {:g} s", id, at_s);
            }
          }
          order.resize(aboard.size());
          std::iota(order.begin(), order.end(), std::size_t{0});
        } else {
          order = carried_order(geometry, from_here, aboard, options.objective);
        }
        if (!std::is_sorted(order.begin(), order.end()))
          notes[s.vehicle] += (notes[s.vehicle].empty() ? "" : "; ") + fmt::format("serves what it carries in a new order from {:g} s", at_s);
        for (std::size_t k : order) {
          const Task& task = aboard[k];
          const std::string& id = task.id;
          const auto leg = geometry.paths().path(p.at(), task.position);
          if (!leg) {
            a.failed.push_back(id);
            a.warnings.push_back(fmt::format("{} can no longer reach {} from where it is", vehicle.name, id));
            continue;
          }
          p.follow(geometry::sample(*leg, geometry.field()), speed);
          p.arrive_no_earlier_than(task.release_s);
          carried_arrivals.push_back({s.vehicle, id, p.clock()});
          p.dwell(task.service_time_s);
          sorties[s.vehicle].back().push_back(id);
        }
        const auto home = geometry.paths().path(p.at(), scenario.base());
        if (!home) {
          a.warnings.push_back(fmt::format("{} can no longer reach the base: it stays where it is", vehicle.name));
          continue;
        }
        p.follow(geometry::sample(*home, geometry.field()), speed);
        ready[s.vehicle] = p.clock() + type.turnaround_s;
      } else {
        ready[s.vehicle] = s.sorties_begun > 0 ? std::max(at_s, s.back_s + type.turnaround_s) : s.free_s;
      }
      sorties_left[s.vehicle] = type.sorties - s.sorties_begun;
    }
    // New tasks known by T and never planned.
    std::set<std::string> planned;
    for (const Route& r : plan.routes) planned.insert(r.tasks.begin(), r.tasks.end());
    for (const Task& t : tl.tasks)
      if (!planned.count(t.id) && wanted(t.id)) pool_ids.push_back(t.id);
    std::erase_if(pool_ids, [&](const std::string& id) { return picked.count(id) > 0; });

    // The remaining problem: one vehicle type per vehicle that can fly another sortie.
    Instance::Data rest = scenario.data();
    rest.name = scenario.name() + "@" + fmt::format("{:g}", at_s);
    rest.obstacles = tl.obstacles;
    rest.tasks.clear();
    for (const std::string& id : pool_ids) rest.tasks.push_back(tasks_world.tasks()[*tasks_world.task_index(id)]);
    rest.vehicle_types.clear();
    std::vector<std::size_t> rest_vehicle;  // residual vehicle -> scenario vehicle
    for (const VehicleState& s : fleet.vehicles) {
      if (tl.lost_s[s.vehicle] || sorties_left[s.vehicle] <= 0) continue;
      if (s.out && !paths[s.vehicle]) continue;
      const Vehicle& vehicle = scenario.vehicles()[s.vehicle];
      VehicleType t = scenario.vehicle_types()[vehicle.type];
      t.name = vehicle.name;
      t.count = 1;
      t.sorties = sorties_left[s.vehicle];
      t.ready_s = ready[s.vehicle];
      t.speed_mps *= tl.factor_at(s.vehicle, at_s);
      rest.vehicle_types.push_back(std::move(t));
      rest_vehicle.push_back(s.vehicle);
    }
    // A carried task another vehicle could reach sooner, alone from the base when it is next ready, is a
    // candidate to hand over: its carrier then comes back sooner (it is handed over only where the whole
    // plan's objective says so).
    if (probe)
      for (const CarriedArrival& c : carried_arrivals) {
        std::vector<VehicleType> others;
        for (const VehicleType& t : rest.vehicle_types)
          if (t.name != scenario.vehicles()[c.vehicle].name) others.push_back(t);
        const Task& task = tasks_world.tasks()[*tasks_world.task_index(c.task)];
        const std::optional<double> sooner = earliest_arrival_alone(map_geometry, rest.base, others, task);
        if (sooner && *sooner < c.arrival_s && within_limit(*sooner, task.deadline_s)) probe->candidates.push_back(c.task);
      }
    if (probe && !spare_out.empty()) {
      std::vector<Task> pool;
      for (const std::string& id : pool_ids) pool.push_back(tasks_world.tasks()[*tasks_world.task_index(id)]);
      const std::vector<Pickups> chosen = choose_pickups(spare_out, pool, map_geometry, rest.base, rest.vehicle_types, options.objective);
      for (std::size_t k = 0; k < chosen.size(); ++k) {
        if (chosen[k].taken.empty()) continue;
        probe->pickups.aboard[spare_out[k].vehicle] = chosen[k].aboard;
        probe->pickups.taken.insert(chosen[k].taken.begin(), chosen[k].taken.end());
      }
    }
    a.remaining_tasks = rest.tasks.size();
    a.ready_vehicles = rest_vehicle.size();

    Plan replanned;
    replanned.scenario = plan.scenario;
    std::vector<std::optional<Route>> continued(fleet.vehicles.size());
    if (!rest.tasks.empty() && rest_vehicle.empty()) {
      for (const Task& t : rest.tasks) a.failed.push_back(t.id);
      a.warnings.push_back(fmt::format("{} task(s) remain and no vehicle can fly another sortie", rest.tasks.size()));
    } else if (!rest.tasks.empty()) {
      const std::vector<bool> servable = servable_alone(map_geometry, scenario.base(), rest.vehicle_types, rest.tasks);
      std::vector<Task> kept;
      for (std::size_t k = 0; k < rest.tasks.size(); ++k) {
        if (servable[k]) {
          kept.push_back(rest.tasks[k]);
          continue;
        }
        a.failed.push_back(rest.tasks[k].id);
        a.warnings.push_back(fmt::format("no vehicle left can carry {} there and back within its range", rest.tasks[k].id));
      }
      rest.tasks = std::move(kept);
    }
    // A deadline no ready vehicle that can carry the task meets any more, even flying straight from the base
    // the moment it is ready, would make every plan infeasible and the search trade it against payload and
    // range: the task is served as early as the rest allows instead, and the validator reports it late.
    for (Task& t : rest.tasks) {
      if (!t.has_deadline()) continue;
      const std::optional<double> earliest = earliest_arrival_alone(map_geometry, rest.base, rest.vehicle_types, t);
      if (!earliest || !within_limit(*earliest, t.deadline_s)) {
        a.warnings.push_back(fmt::format("{} can no longer be reached by its deadline ({:g} s): it is served late", t.id, t.deadline_s));
        t.deadline_s = no_deadline;
      }
    }
    if (!rest.tasks.empty() && !rest_vehicle.empty()) {
      const Instance residual(std::move(rest));
      pipeline::SolveOptions o = attempt_options();
      o.smoothing = pipeline::Smoothing::none;
      o.certificate = false;  // reset below: a bound on the remaining problem proves nothing about the mission
      // The residual's obstacles are the map's: its graphs are not built again.
      const RemainingPlan solved = solve_remaining(residual, o, started, &map_geometry);
      a.failed.insert(a.failed.end(), solved.failed.begin(), solved.failed.end());
      a.warnings.insert(a.warnings.end(), solved.warnings.begin(), solved.warnings.end());
      replanned.method = solved.plan.method.empty() ? plan.method : solved.plan.method;
      // The limit the replan was given, not the share of it this attempt's solves counted to.
      if (!solved.plan.method.empty() && options.time_limit_s > 0.0) set_method(replanned.method, "time_limit_s", options.time_limit_s);
      if (solved.solves > 1) set_method(replanned.method, "replan.solves", static_cast<std::int64_t>(solved.solves));
      for (const Route& r : solved.plan.routes) {
        const std::size_t rv = *residual.vehicle_index(r.vehicle);
        continued[rest_vehicle[rv]] = r;
      }
    } else {
      replanned.method = plan.method;
    }
    set_method(replanned.method, "replan.at_s", at_s);
    set_method(replanned.method, "replan.events", static_cast<std::int64_t>(events.size()));

    // Each vehicle's route: what it flew, the sortie it finished, then its new sorties.
    for (const VehicleState& s : fleet.vehicles) {
      const Vehicle& vehicle = scenario.vehicles()[s.vehicle];
      const VehicleType& type = scenario.vehicle_types()[vehicle.type];
      const double speed = type.speed_mps * tl.factor_at(s.vehicle, at_s);
      std::optional<TimedPath>& p = paths[s.vehicle];
      if (const std::optional<Route>& next = continued[s.vehicle]) {
        if (!p) p.emplace(geometry::Polyline{}, std::vector<double>{});
        if (p->empty()) p->start(scenario.base(), ready[s.vehicle]);
        p->set_clock(std::max(p->clock(), ready[s.vehicle]));
        // Walk the continuation's path; dwell where it meets its next stop (a task, the base between sorties).
        const std::vector<std::vector<std::string>> parts = sorties_of(*next);
        struct Stop {
          geometry::Point position;
          double dwell_s, release_s;
        };
        std::vector<Stop> stop_list;
        for (std::size_t k = 0; k < parts.size(); ++k) {
          if (k > 0) stop_list.push_back({scenario.base(), type.turnaround_s, 0.0});
          for (const std::string& id : parts[k]) {
            const Task& task = tasks_world.tasks()[*tasks_world.task_index(id)];
            stop_list.push_back({task.position, task.service_time_s, task.release_s});
          }
        }
        std::size_t next_stop = 0;
        for (std::size_t i = 1; i < next->path.size(); ++i) {
          p->follow({p->at(), next->path[i]}, speed);
          if (next_stop < stop_list.size() && geometry::distance(next->path[i], stop_list[next_stop].position) <= stop_tolerance_m) {
            p->arrive_no_earlier_than(stop_list[next_stop].release_s);
            p->dwell(stop_list[next_stop].dwell_s);
            ++next_stop;
          }
        }
        for (std::size_t k = 0; k < parts.size(); ++k) sorties[s.vehicle].push_back(parts[k]);
      }
      if (!p || p->empty()) continue;
      Route route;
      route.vehicle = vehicle.name;
      route.path = std::move(p->points());
      route.times = std::move(p->times());
      for (const auto& sortie : sorties[s.vehicle]) {
        if (sortie.empty()) continue;
        route.tasks.insert(route.tasks.end(), sortie.begin(), sortie.end());
        route.sorties.push_back(sortie);
      }
      if (route.sorties.size() <= 1) route.sorties.clear();
      if (s.route) route.notes = s.route->notes;
      route.notes.push_back(fmt::format("replanned at {:g} s", at_s));
      if (!notes[s.vehicle].empty()) route.notes.push_back(notes[s.vehicle]);
      replanned.routes.push_back(std::move(route));
    }
    replanned = with_recomputed_metrics(tasks_world, std::move(replanned));
    a.report = validation::validate_with_events(scenario, events, replanned);
    a.plan = std::move(replanned);
    return a;
  };

  // Serving pool tasks from spare supplies, and handing carried tasks over, are each tried where the probe
  // finds some worth it; the better replan is kept (valid first, then fewer failed tasks, then the
  // objective), the hand-over on top of the better of the first two. Under a time limit every replan counts
  // from `started` (each solve's time_limit_s is its deadline less `started`): with k replans to try, the
  // i-th ends at i/k of what was left after the probe, the last at the replan's deadline; a later one is
  // tried only if a quarter of the limit is left: a search that overran its share (the memetic's first
  // population is not cut short) leaves no time for another. The plain replan is also the probe: its
  // continuations tell which pick-ups and hand-overs to try.
  Probe probe;
  const bool timed = options.time_limit_s > 0.0;
  const auto spent_s = [&] { return std::chrono::duration<double>(pipeline::Clock::now() - started).count(); };
  std::size_t tries = 1;
  std::optional<double> spent_at_probe;
  const auto probed = [&] {  // once the probe's part of the plain replan is done, before its solve
    if (spent_at_probe) return;
    tries = 1 + !probe.pickups.taken.empty() + !probe.candidates.empty();
    spent_at_probe = spent_s();
  };
  const auto options_for = [&](std::size_t i) {
    probed();
    pipeline::SolveOptions each = options;
    if (timed && i < tries)
      each.time_limit_s = *spent_at_probe + std::max(options.time_limit_s - *spent_at_probe, 0.0) *
                                                static_cast<double>(i) / static_cast<double>(tries);
    return each;
  };
  const auto time_left = [&] { return !timed || options.time_limit_s - spent_s() >= 0.25 * options.time_limit_s; };
  const auto rank = [&](const Replanned& r) {
    return std::make_tuple(!r.report.valid(), r.failed.size(), plan_objective(r.plan, options.objective));
  };
  const auto say_picked_up = [](Replanned& r, const PickupPlan& pickups) {
    if (pickups.taken.empty()) return;
    r.picked_up.assign(pickups.taken.begin(), pickups.taken.end());
    set_method(r.plan.method, "replan.picked_up", static_cast<std::int64_t>(pickups.taken.size()));
  };
  std::size_t tried = 1;
  Replanned chosen = attempt({}, {}, [&] { return options_for(1); }, &probe);
  probed();
  PickupPlan pickups;
  if (!probe.pickups.taken.empty() && time_left()) {
    Replanned picking = attempt({}, probe.pickups, [&, i = ++tried] { return options_for(i); }, nullptr);
    if (rank(picking) < rank(chosen)) {
      say_picked_up(picking, probe.pickups);
      chosen = std::move(picking);
      pickups = probe.pickups;
    }
  }
  if (!probe.candidates.empty() && time_left()) {
    Replanned handing = attempt(std::set<std::string>(probe.candidates.begin(), probe.candidates.end()), pickups,
                                [&, i = ++tried] { return options_for(i); }, nullptr);
    if (rank(handing) < rank(chosen)) {
      say_picked_up(handing, pickups);
      handing.handed_over = probe.candidates;
      set_method(handing.plan.method, "replan.handed_over", static_cast<std::int64_t>(probe.candidates.size()));
      chosen = std::move(handing);
    }
  }
  out.failed.insert(out.failed.end(), chosen.failed.begin(), chosen.failed.end());
  out.warnings.insert(out.warnings.end(), chosen.warnings.begin(), chosen.warnings.end());
  out.remaining_tasks = chosen.remaining_tasks;
  out.ready_vehicles = chosen.ready_vehicles;
  Plan replanned = std::move(chosen.plan);
  validation::ValidationReport report = std::move(chosen.report);

  // The plan as it was, where it still holds and is no worse.
  Plan as_was = with_recomputed_metrics(tasks_world, plan);
  const validation::ValidationReport was = validation::validate_with_events(scenario, events, as_was);
  if (was.valid() && (!report.valid() || plan_objective(as_was, options.objective) <= plan_objective(replanned, options.objective))) {
    out.kept = true;
    out.plan = std::move(as_was);
    out.report = was;
    set_method(out.plan.method, "replan.at_s", at_s);
    set_method(out.plan.method, "replan.kept", true);
  } else {
    out.plan = std::move(replanned);
    out.report = std::move(report);
    out.picked_up = chosen.picked_up;
    out.handed_over = chosen.handed_over;
    for (const std::string& id : out.picked_up)
      out.warnings.push_back(fmt::format("{} is served from the spare supplies of a vehicle out on a sortie", id));
    for (const std::string& id : out.handed_over)
      out.warnings.push_back(fmt::format("{} is handed over by the vehicle carrying it: another serves it sooner", id));
  }
  // The verdict under the events decides the status; a certificate of the plan at time 0 proves nothing now.
  out.plan.violations = out.report.violations;
  out.plan.status = out.report.valid() ? PlanStatus::feasible : PlanStatus::infeasible;
  out.plan.reason = out.report.valid() ? "" : validation::format_violation(out.report.violations.front());
  out.plan.certificate.reset();
  return out;
}

}  // namespace rescueplan::replanning
