#pragma once
// Replanning from the state of the fleet at a time T (docs/replanning.md). What was flown by T stays exactly
// as it was. A vehicle out on a sortie finishes it with the supplies it carries, from where it is, by the
// shortest way that avoids every obstacle in force at T (leaving a new obstacle straight out if caught
// inside one), then returns to the base; every other task still wanted (new ones included, those of lost
// vehicles and of sorties not begun) forms the remaining problem, an ordinary instance whose vehicles are
// ready when they are next at the base, with the sorties they have left and their current speed. Any
// allocation method solves it; its routes continue each vehicle's route. A vehicle out whose type loads
// spare supplies may also serve pool tasks on its way home (pickups.h), where the whole plan is better so.
//
// The plan as it was is kept instead whenever it is still valid and no worse, so that replanning with nothing
// new never makes a mission worse.
//
//   const Replanned r = replan(scenario, events, plan, 600.0, options);
//   write_plan("new.plan.json", r.plan);

#include <string>
#include <vector>

#include "formulation/mission_events.h"
#include "formulation/plan.h"
#include "pipeline/methods.h"
#include "pipeline/solve_options.h"
#include "validation/validate.h"

namespace rescueplan::replanning {

struct Replanned {
  Plan plan;  // names its tasks in with_all_tasks(scenario, timeline of the events up to T)
  validation::ValidationReport report;  // validate_with_events of that plan under the events up to T
  bool kept = false;                    // the plan as it was (still valid, no worse)
  std::vector<std::string> failed;      // tasks wanted at T that no vehicle can serve
  std::vector<std::string> warnings;    // for a person: a vehicle leaving an obstacle, a task dropped
  std::vector<std::string> picked_up;   // pool tasks served from the spare supplies of vehicles out
  std::vector<std::string> handed_over; // carried tasks handed over to another vehicle
  std::size_t remaining_tasks = 0;      // the remaining problem's size
  std::size_t ready_vehicles = 0;
};

// `events` may hold events after T: they are not known yet and are ignored. `source` names the plan in
// messages. The allocation runs with options.smoothing ignored: the continuations are geodesic (their times
// follow from the vehicles' ready times, which a smoothed speed profile does not know).
// options.time_limit_s bounds the whole replan, counted from `started` (a command passes its own start): one
// deadline shared by every solve of the remaining problem, each getting what is left (docs/time-limits.md).
// Throws InputError on a plan that does not say where its vehicles are, std::invalid_argument on options a
// method refuses.
Replanned replan(const Instance& scenario, const MissionEvents& events, const Plan& plan, double at_s,
                 const pipeline::SolveOptions& options, const std::string& source = "plan",
                 pipeline::Clock::time_point started = pipeline::Clock::now());

// The objective value of a plan as replanning compares them (makespan, distance or weighted latency).
double plan_objective(const Plan& plan, Objective objective);

}  // namespace rescueplan::replanning
