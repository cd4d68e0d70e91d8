#pragma once
// The mission simulator: plans at time 0, replans at each event time from the state the fleet is then in,
// and compares what was flown against two baselines on the same events: no replanning (the first plan flown
// as it was; what it can no longer do fails) and the offline plan that knew every event at time 0.
//
//   const Simulation run = simulate(scenario, events, options);
//   run.executed;   // one plan of what was really flown (validate_with_events accepts it when valid)

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formulation/mission_events.h"
#include "formulation/plan.h"
#include "pipeline/solve_options.h"

namespace rescueplan::replanning {

// A mission's outcome over the tasks still wanted at its end (not cancelled).
struct MissionFigures {
  double weighted_latency_s = 0.0;  // over the tasks served
  double makespan_s = 0.0;
  int served = 0;
  int late = 0;
  int failed = 0;  // wanted, never served
};

struct SimulationStep {
  double at_s = 0.0;
  std::string events;  // the event types at this time, "new_task+obstacle"
  double wall_s = 0.0;  // the replan's wall time
  bool kept = false;    // the plan as it was still held
  MissionFigures before, after;  // the plan in force before and after, as planned
  std::vector<std::string> warnings;  // the replan's (Replanned::warnings): tasks left out or served late, named
  std::vector<std::string> picked_up, handed_over;  // the replan's (Replanned::picked_up, handed_over)
};

struct Simulation {
  std::vector<Plan> plans;  // the plan at 0, then the plan after each step
  std::vector<SimulationStep> steps;
  Plan executed;            // == plans.back(): every replan keeps what was flown
  MissionFigures flown, no_replanning, offline;
  // The offline baseline's scenario (every event known at 0: one vehicle type per vehicle still flying,
  // named after it; new tasks released at their event's time) and its plan; none when nothing could be
  // planned.
  std::optional<Instance> offline_scenario;
  Plan offline_plan;
  // What foresight alone buys: over the tasks an event put in the pool (new ones, and those a lost vehicle
  // had not reached), priority x how much later than the offline plan any vehicle could reach each from
  // where the fleet stood at that event (a vehicle out flying straight home, dropping what it carries,
  // turning around, then straight there; one whose type loads spare supplies also straight from where it
  // is, when its sortie's unused supplies carry the task). No replan from that fleet reaches those tasks sooner, so this
  // much of the gap to the offline plan is the events', not the replans'.
  double forced_delay_s = 0.0;
  // Per such task (by id), that earliest reach at its event.
  std::map<std::string, double> earliest_reach_s;
};

// Throws like pipeline::solve and replan.
Simulation simulate(const Instance& scenario, const MissionEvents& events, const pipeline::SolveOptions& options);

// The figures of `plan` (naming tasks in with_all_tasks(scenario, timeline_of(scenario, events))) under the
// events: tasks cancelled before they were reached do not count; wanted tasks it does not reach fail.
MissionFigures figures_of(const Instance& scenario, const MissionEvents& events, const Plan& plan);

// The first plan flown without replanning: a lost vehicle reaches nothing after its loss, a vehicle whose
// path enters a new obstacle after its time reaches nothing beyond that point, a slowed vehicle arrives
// later by the factor, and new tasks fail.
MissionFigures without_replanning(const Instance& scenario, const MissionEvents& events, const Plan& plan);

}  // namespace rescueplan::replanning
