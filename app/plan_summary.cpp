#include "app/plan_summary.h"

#include <fmt/format.h>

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
  out << fmt::format("  {:<10} {:>5} {:>9} {:>11} {:>10} {:>7}  tasks\n", "vehicle", "tasks", "load kg", "distance km",
                     "duration", "range");
  for (const Route& r : plan.routes) {
    const VehicleType* type = instance.type_of_vehicle(r.vehicle);
    const double range = type ? type->range_m : 0.0;
    std::string tasks;
    for (const std::string& t : r.tasks) tasks += (tasks.empty() ? "" : " ") + t;
    out << fmt::format("  {:<10} {:>5} {:>9.1f} {:>11.3f} {:>6.1f} min {:>6.1f}%  {}\n", r.vehicle, r.tasks.size(),
                       r.load_kg, r.distance_m / 1000.0, r.duration_s / 60.0,
                       std::isfinite(range) && range > 0 ? 100.0 * r.distance_m / range : 0.0, tasks);
  }
  for (const Violation& v : plan.violations) out << "  violation: " << v.code << " " << v.vehicle << " " << v.message << "\n";
}

}  // namespace rescueplan::app
