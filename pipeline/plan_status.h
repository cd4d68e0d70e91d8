#pragma once
// The last stage before a plan is written: the independent validator's verdict goes into the plan, and an
// invalid plan is never labelled feasible or optimal.

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "validation/validate.h"

namespace rescueplan::pipeline {

// Writes the violations into the plan; an invalid plan becomes "infeasible" with the first violation as
// the reason, and a plan that was infeasible only by an earlier validation and is now valid becomes
// "feasible" again. Returns the report.
validation::ValidationReport apply_validation(const Instance& instance, Plan& plan);

}  // namespace rescueplan::pipeline
