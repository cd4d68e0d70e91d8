#pragma once
// What the mission page needs of a plan beyond its file's structure (formulation/plan_io.h reads that): that
// it is a plan of this scenario, so that every vehicle and task it names can be drawn and timed.

#include <string>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::viewer {

// Throws InputError "<plan_file>: <field>: <problem>" when the plan names another scenario (a non-empty
// `scenario` that is not the instance's name), a vehicle or task the instance does not have, or a route
// whose `times` are not one per path point, or decrease. Everything else a plan may get wrong (a path
// through an obstacle, a late task, a missing task) is shown on the page, as the validator reports it.
void require_plan_of_scenario(const Instance& instance, const Plan& plan, const std::string& plan_file);

}  // namespace rescueplan::viewer
