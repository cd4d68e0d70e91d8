#pragma once

#include <ostream>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::app {

// For a person: makespan in minutes, distance in km, energy, and per vehicle tasks, load, distance,
// duration and range used.
void print_plan_summary(const Instance& instance, const Plan& plan, double runtime_s, std::ostream& out);

}  // namespace rescueplan::app
