#include "app/plan_summary.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "formulation/evaluate.h"

namespace rescueplan::app {

void print_plan_summary(const Instance& instance, const Plan& plan, double runtime_s, std::ostream& out) {
  auto method = [&](const char* key) {
    const MethodValue* v = find_method(plan.method, key);
    if (!v) return std::string("-");
    return std::visit([](const auto& x) { return fmt::format("{}", x); }, *v);
  };
  out << fmt::format("{}: {} ({} allocation, {} sequencing, {} paths, objective {}), {:.2f} s\n", plan.scenario,
                     to_string(plan.status), method("allocation"), method("sequencing"), method("paths"),
                     method("objective"), runtime_s);
  if (!plan.reason.empty()) out << "  reason: " << plan.reason << "\n";
  out << fmt::format("  makespan {:.2f} min, total distance {:.3f} km, energy {:.4g} J, {} vehicle(s) used\n",
                     plan.summary.makespan_s / 60.0, plan.summary.total_distance_m / 1000.0, plan.summary.energy_j,
                     plan.routes.size());
  if (plan.summary.weighted_latency_s)
    out << fmt::format("  weighted latency {:.1f} min (sum of priority x arrival), {} late task(s)\n",
                       *plan.summary.weighted_latency_s / 60.0, plan.summary.late_tasks.value_or(0));
  // "range": the longest sortie's share of the range, which holds per sortie; "|" separates sorties.
  out << fmt::format("  {:<10} {:>5} {:>9} {:>11} {:>10} {:>7}  tasks\n", "vehicle", "tasks", "load kg", "distance km",
                     "duration", "range");
  for (const Route& r : plan.routes) {
    const VehicleType* type = instance.type_of_vehicle(r.vehicle);
    const double range = type ? type->range_m : 0.0;
    std::string tasks;
    double longest = r.distance_m;
    if (r.sorties.size() > 1) {
      for (const auto& sortie : r.sorties) {
        tasks += tasks.empty() ? "" : " | ";
        for (std::size_t i = 0; i < sortie.size(); ++i) tasks += (i ? " " : "") + sortie[i];
      }
      try {
        const RouteMetrics m = evaluate_route(instance, r);
        if (!m.sortie_distance_m.empty()) longest = *std::max_element(m.sortie_distance_m.begin(), m.sortie_distance_m.end());
      } catch (const std::invalid_argument&) {
        // An unknown vehicle or task: the validator names it below; the whole route stands in.
      }
    } else {
      for (const std::string& t : r.tasks) tasks += (tasks.empty() ? "" : " ") + t;
    }
    out << fmt::format("  {:<10} {:>5} {:>9.1f} {:>11.3f} {:>6.1f} min {:>6.1f}%  {}\n", r.vehicle, r.tasks.size(),
                       r.load_kg, r.distance_m / 1000.0, r.duration_s / 60.0,
                       std::isfinite(range) && range > 0 ? 100.0 * longest / range : 0.0, tasks);
  }
  if (plan.certificate) {
    // The allocation's proof beside the plan's own figures: what the paths and the speed profile add.
    const Certificate& c = *plan.certificate;
    const bool makespan = c.objective == "makespan", latency = c.objective == "latency";
    const double scale = makespan || latency ? 1.0 / 60.0 : 1e-3;
    const char* unit = makespan || latency ? "min" : "km";
    const auto figure = [&](double v) { return std::isfinite(v) ? fmt::format("{:.2f} {}", v * scale, unit) : std::string("none"); };
    out << fmt::format("  certificate ({} model): {} {}, lower bound {} ({}), gap {}\n", c.model, c.objective,
                       figure(c.objective_value), figure(c.lower_bound), c.lower_bound_name,
                       std::isfinite(c.gap_pct) ? fmt::format("{:.2f} %", c.gap_pct) : std::string("unknown"));
    const double own = makespan  ? plan.summary.makespan_s
                       : latency ? plan.summary.weighted_latency_s.value_or(std::nan(""))
                                 : plan.summary.total_distance_m;
    if (std::isfinite(c.objective_value))
      out << fmt::format("  this plan's {} {} is {:+.2f} {} from the certificate's (paths{})\n", c.objective, figure(own),
                         (own - c.objective_value) * scale, unit,
                         find_method(plan.method, "smoothing") && method("smoothing") != "none" ? ", smoothing and speed profile" : "");
  }
  for (const Violation& v : plan.violations) out << "  violation: " << v.code << " " << v.vehicle << " " << v.message << "\n";
}

}  // namespace rescueplan::app
