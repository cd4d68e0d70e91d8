#include "smoothing/plan_smoothing.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

#include "formulation/evaluate.h"
#include "geometry/clearance.h"

namespace rescueplan::smoothing {
namespace {

constexpr double kOnPath_m = 1e-3;

const VehicleType& type_of(const Instance& instance, const Route& route) {
  const auto v = instance.vehicle_index(route.vehicle);
  if (!v) throw std::invalid_argument("route of \"" + route.vehicle + "\": no such vehicle in the scenario");
  return instance.vehicle_types()[instance.vehicles()[*v].type];
}

}  // namespace

std::string PlanSmoothingOptions::invalid_reason() const {
  if (const std::string r = smoothing.invalid_reason(); !r.empty()) return r;
  if (!(air_min_turn_radius_m >= 0.0)) return "air_min_turn_radius_m must be >= 0";
  if (!(longitudinal_accel_mps2 > 0.0) || !(lateral_accel_mps2 > 0.0)) return "acceleration limits must be > 0";
  if (threads < 0) return "threads must be >= 0";
  return "";
}

std::string stopped_by_deadline_warning(std::size_t routes) {
  return fmt::format("smoothing stopped by the time limit: {} route(s) keep their unsmoothed paths", routes);
}

SmoothingInput smoothing_input(const Instance& instance, const Route& route, const PlanSmoothingOptions& options) {
  const VehicleType& type = type_of(instance, route);
  SmoothingInput in;
  in.min_turn_radius_m = type.kind == VehicleKind::ground ? type.min_turn_radius_m : options.air_min_turn_radius_m;
  in.blocking_discs = instance.blocking_discs(type.kind);
  in.max_length_m = type.range_m;
  in.speed = SpeedLimits{type.speed_mps, options.longitudinal_accel_mps2, options.lateral_accel_mps2};

  in.path = route.path;
  in.fixed_indices = {0};
  in.service_times_s = {0.0};
  // The stops to hold fixed: every task, and the base between two sorties, where the vehicle spends its
  // turnaround (so the speed profile's times include it, as the timing rule of docs/formats.md does).
  struct Stop {
    std::string name;
    geometry::Point position;
    double service_s;
    double release_s = 0.0;
  };
  std::vector<Stop> stops;
  const auto sorties = sorties_consistent(route) ? sorties_of(route) : std::vector<std::vector<std::string>>{route.tasks};
  for (std::size_t s = 0; s < sorties.size(); ++s) {
    if (s > 0) stops.push_back({"the base between sorties", instance.base(), type.turnaround_s});
    for (const std::string& id : sorties[s]) {
      const auto k = instance.task_index(id);
      if (!k) throw std::invalid_argument(fmt::format("route of {}: unknown task \"{}\"", route.vehicle, id));
      stops.push_back({"task " + id, instance.tasks()[*k].position, instance.tasks()[*k].service_time_s,
                       instance.tasks()[*k].release_s});
    }
  }
  if (sorties.size() > 1) in.max_length_m = type.range_m * static_cast<double>(sorties.size());
  std::size_t segment = 0;
  for (const Stop& stop : stops) {
    bool found = false;
    for (; segment + 1 < in.path.size() && !found; ++segment) {
      const geometry::Point a = in.path[segment], b = in.path[segment + 1];
      if (geometry::distance_to_segment(stop.position, a, b) > kOnPath_m) continue;
      // The stop is met at the segment's end, or inside it, where it becomes a vertex. (Its start is the
      // previous fixed point, or the end of a segment already passed.)
      const std::size_t at = segment + 1;
      if (geometry::distance(stop.position, b) > kOnPath_m)
        in.path.insert(in.path.begin() + static_cast<std::ptrdiff_t>(at), stop.position);
      in.path[at] = stop.position;  // exactly the stop, so the smoother holds it there
      in.fixed_indices.push_back(at);
      in.service_times_s.push_back(stop.service_s);
      if (instance.has_release_times()) in.earliest_arrivals_s.push_back(stop.release_s);
      segment = at;
      found = true;
    }
    if (!found)
      throw std::invalid_argument(fmt::format("route of {}: {} is not on its path (run rescueplan validate)",
                                              route.vehicle, stop.name));
  }
  if (in.path.size() < 2 || in.fixed_indices.back() == in.path.size() - 1)
    throw std::invalid_argument(fmt::format("route of {}: the path must return to the base after its last task", route.vehicle));
  in.fixed_indices.push_back(in.path.size() - 1);
  in.service_times_s.push_back(0.0);
  if (instance.has_release_times()) {
    in.earliest_arrivals_s.insert(in.earliest_arrivals_s.begin(), 0.0);  // the start
    in.earliest_arrivals_s.push_back(0.0);                               // the end
  }
  return in;
}

PlanSmoothing smooth_plan(const Instance& instance, const Plan& plan, const PlanSmoothingOptions& options) {
  if (const std::string r = options.invalid_reason(); !r.empty()) throw std::invalid_argument(r);
  PlanSmoothing out;
  out.plan = plan;
  std::vector<Route>& routes = out.plan.routes;
  // Each route's result and failure in its own slot, so that the plan and the first error reported (in plan
  // order) are the same whatever the threads did first.
  std::vector<std::optional<SmoothingResult>> results(routes.size());
  std::vector<std::exception_ptr> errors(routes.size());
  std::vector<char> stopped(routes.size(), 0);
  const auto smooth_one = [&](std::size_t k) {
    const Route& route = routes[k];
    if (route.tasks.empty() || route.path.size() < 2) return;
    if (options.smoothing.deadline && std::chrono::steady_clock::now() >= *options.smoothing.deadline) {
      stopped[k] = 1;
      return;
    }
    try {
      results[k] = smooth_path(smoothing_input(instance, route, options), options.smoothing);
      // Waypoints the clock cut short are not the smoother's answer: the route keeps its input path.
      if (results[k]->stopped_by_deadline) {
        results[k].reset();
        stopped[k] = 1;
      }
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Under a deadline the shortest paths (the fewest waypoints) go first, so that the time smooths as many
  // routes as it can rather than spending itself on a long one the deadline then cuts. Each result has its
  // slot, so the order changes nothing else.
  std::vector<std::size_t> order(routes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (options.smoothing.deadline) {
    std::vector<double> length(routes.size());
    for (std::size_t k = 0; k < routes.size(); ++k) length[k] = geometry::length(routes[k].path);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return length[a] < length[b]; });
  }
  if (threads == 1) {
    for (std::size_t k : order) smooth_one(k);
  } else {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, order.size(), [&](std::size_t i) { smooth_one(order[i]); });
    });
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  for (std::size_t k = 0; k < routes.size(); ++k) {
    if (stopped[k]) {
      routes[k].notes.push_back(kStoppedByDeadlineNote);
      out.routes.push_back({routes[k].vehicle, "not smoothed: stopped by the time limit"});
      ++out.stopped_routes;
    }
    if (!results[k]) continue;
    Route& route = routes[k];
    SmoothingResult& result = *results[k];
    std::string brief = result.BriefReport();
    route.path = std::move(result.path);
    route.times = std::move(result.times_s);
    route.notes.clear();
    for (std::size_t leg = 0; leg < result.legs.size(); ++leg)
      if (result.legs[leg].status != LegStatus::kSmoothed)
        route.notes.push_back(fmt::format("leg {}: {}", leg, to_string(result.legs[leg].status)));
    out.routes.push_back({route.vehicle, std::move(brief)});
    results[k].reset();
  }
  set_method(out.plan.method, "smoothing", std::string("ceres"));
  set_method(out.plan.method, "smoothing.spacing_m", options.smoothing.spacing_m);
  set_method(out.plan.method, "smoothing.longitudinal_accel_mps2", options.longitudinal_accel_mps2);
  set_method(out.plan.method, "smoothing.lateral_accel_mps2", options.lateral_accel_mps2);
  if (out.stopped_routes > 0)
    set_method(out.plan.method, "smoothing.routes_stopped_by_time_limit", static_cast<std::int64_t>(out.stopped_routes));
  if (options.air_min_turn_radius_m > 0) set_method(out.plan.method, "smoothing.air_min_turn_radius_m", options.air_min_turn_radius_m);
  out.plan = with_recomputed_metrics(instance, std::move(out.plan));
  return out;
}

}  // namespace rescueplan::smoothing
