#pragma once
// The validator for a plan flown while the world changed (`validate --events`): everything validate_plan
// checks, in the scenario with every task the events add, and what the events require besides. An obstacle
// binds only from its time (a vehicle caught inside may leave it straight outwards), a lost vehicle goes no
// further, a new task is not reached before it is known, a slowed vehicle keeps its reduced speed, and a
// cancelled task need not be served (served after its cancellation, it is a warning).

#include "formulation/instance.h"
#include "formulation/mission_events.h"
#include "formulation/plan.h"
#include "validation/validate.h"

namespace rescueplan::validation {

// `plan` names its tasks in with_all_tasks(scenario, timeline_of(scenario, events)).
ValidationReport validate_with_events(const Instance& scenario, const MissionEvents& events, const Plan& plan,
                                      const ValidationOptions& options = {});

// How far from straight out (relative sine of the angle) the way out of a new obstacle may turn.
inline constexpr double escape_direction_tolerance = 1e-6;

}  // namespace rescueplan::validation
