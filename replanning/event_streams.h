#pragma once
// Seeded event streams for measuring what replanning buys (`rescueplan bench replan`): new casualties, a
// building collapsing across a route, a lost vehicle, drawn against the plan at time 0 so that each event
// matters to it.

#include "core/random.h"
#include "formulation/mission_events.h"
#include "formulation/plan.h"

namespace rescueplan::replanning {

struct EventStreamOptions {
  int new_tasks = 3;
  bool collapse = true;
  bool lost_vehicle = true;
};

// Times fall inside the plan's makespan: new tasks in its first 60 %, the collapse in 10-40 % ahead of a
// vehicle on its route (never over a task or the base), the loss of a vehicle in 20-60 % of its route.
// New tasks lie in the map outside every obstacle, within a straight there-and-back of 70 % of the longest
// range that carries them; critical ones (priority 9) have a deadline. The stream is valid for parse_events.
MissionEvents random_event_stream(const Instance& scenario, const Plan& plan, Rng& rng, const EventStreamOptions& options = {});

}  // namespace rescueplan::replanning
