#include "replanning/remaining_solve.h"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <set>
#include <tuple>

#include "formulation/evaluate.h"
#include "formulation/tolerance.h"
#include "pipeline/solve.h"

namespace rescueplan::replanning {
namespace {

// What the plan asks of a task that it cannot give: why it is an offender.
struct Offence {
  std::string task;
  bool cannot_carry = false;  // heavier than the payload of the vehicle it was put on
  double measure = 0.0;       // demand (payload) or distance from the base (range, missing)
  std::string reason;
};

struct Offences {
  std::vector<std::string> late;  // reached after their deadline
  std::vector<Offence> tasks;     // in sorties over their limits, or not served
};

Offences offences_of(const Instance& instance, const Plan& plan) {
  Offences out;
  std::set<std::string> served;
  for (const Route& route : plan.routes) {
    const VehicleType* type = instance.type_of_vehicle(route.vehicle);
    if (!type) continue;
    served.insert(route.tasks.begin(), route.tasks.end());
    const RouteMetrics m = evaluate_route(instance, route);
    for (std::size_t i = 0; i < route.tasks.size() && i < m.arrivals_s.size(); ++i) {
      const Task& task = instance.tasks()[*instance.task_index(route.tasks[i])];
      if (!within_limit(m.arrivals_s[i], task.deadline_s)) out.late.push_back(task.id);
    }
    const std::vector<std::vector<std::string>> sorties = sorties_of(route);
    for (std::size_t k = 0; k < sorties.size(); ++k) {
      const bool heavy = k < m.sortie_load_kg.size() && !within_limit(m.sortie_load_kg[k], type->payload_kg);
      const bool far = k < m.sortie_distance_m.size() && !within_limit(m.sortie_distance_m[k], type->range_m);
      if (!heavy && !far) continue;
      const std::string why =
          heavy ? fmt::format("a sortie of {} would carry {:g} kg, over its payload of {:g} kg", type->name, m.sortie_load_kg[k], type->payload_kg)
                : fmt::format("a sortie of {} would fly {:.0f} m, over its range of {:g} m", type->name, m.sortie_distance_m[k], type->range_m);
      for (const std::string& id : sorties[k]) {
        const Task& task = instance.tasks()[*instance.task_index(id)];
        Offence o{id, heavy && !within_limit(task.demand_kg, type->payload_kg),
                  heavy ? task.demand_kg : geometry::distance(instance.base(), task.position), why};
        out.tasks.push_back(std::move(o));
      }
    }
  }
  for (const Task& t : instance.tasks())
    if (!served.count(t.id))
      out.tasks.push_back({t.id, false, geometry::distance(instance.base(), t.position), "no route serves it"});
  return out;
}

// The task to leave out: one its vehicle cannot carry at all if any, else any offender; then the lowest
// priority, the largest measure, the smallest id.
const Offence& to_leave_out(const Instance& instance, const std::vector<Offence>& offences) {
  const bool any_cannot = std::any_of(offences.begin(), offences.end(), [](const Offence& o) { return o.cannot_carry; });
  const Offence* best = nullptr;
  const auto key = [&](const Offence& o) {
    return std::make_tuple(instance.tasks()[*instance.task_index(o.task)].priority, -o.measure, o.task);
  };
  for (const Offence& o : offences) {
    if (any_cannot && !o.cannot_carry) continue;
    if (!best || key(o) < key(*best)) best = &o;
  }
  return *best;
}

bool valid(const Plan& plan) {
  return plan.violations.empty() && (plan.status == PlanStatus::feasible || plan.status == PlanStatus::optimal);
}

}  // namespace

RemainingPlan solve_remaining(const Instance& remaining, const pipeline::SolveOptions& options,
                              pipeline::Clock::time_point started, const GeometryProfiles* same_map) {
  RemainingPlan out;
  Instance::Data data = remaining.data();
  // Every round lifts a deadline or leaves a task out, so this many rounds always end with a plan or
  // nothing left to plan.
  const std::size_t rounds = 2 * data.tasks.size() + 2;
  for (std::size_t round = 0; round < rounds && !data.tasks.empty(); ++round) {
    const Instance current(data);
    out.plan = pipeline::solve(current, options, {}, started, same_map).plan;
    ++out.solves;
    out.valid = valid(out.plan);
    if (out.valid) return out;
    const Offences offences = offences_of(current, out.plan);

    // 1. Deadlines: of the late tasks and of those in a sortie over its limits; all of them when those
    // have none (the search may have traded another vehicle's limit for a deadline elsewhere).
    std::set<std::string> lift(offences.late.begin(), offences.late.end());
    for (const Offence& o : offences.tasks) lift.insert(o.task);
    const auto has_deadline = [&](const Task& t) { return t.has_deadline() && (lift.empty() || lift.count(t.id)); };
    if (std::none_of(data.tasks.begin(), data.tasks.end(), has_deadline)) lift.clear();
    bool lifted = false;
    for (Task& t : data.tasks) {
      if (!t.has_deadline() || (!lift.empty() && !lift.count(t.id))) continue;
      out.relaxed.push_back(t.id);
      out.warnings.push_back(fmt::format(
          "no plan was found that serves every task and meets the deadline of {} ({:g} s): it is served as early as the rest allows, possibly late",
          t.id, t.deadline_s));
      t.deadline_s = no_deadline;
      lifted = true;
    }
    if (lifted) continue;

    // 2. No deadline left: leave one task out.
    if (offences.tasks.empty()) break;  // invalid for a reason that no task explains: reported as it is
    const Offence& o = to_leave_out(current, offences.tasks);
    out.failed.push_back(o.task);
    out.warnings.push_back(fmt::format("{} is left out: no plan was found that keeps every vehicle within its limits and serves it ({})", o.task, o.reason));
    data.tasks.erase(std::find_if(data.tasks.begin(), data.tasks.end(), [&](const Task& t) { return t.id == o.task; }));
  }
  if (data.tasks.empty()) {
    out.plan = Plan{};
    out.valid = true;
  }
  return out;
}

}  // namespace rescueplan::replanning
