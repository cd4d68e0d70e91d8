#include "pipeline/certificate.h"

#include <cmath>
#include <limits>

#include "formulation/exact/gap_report.h"
#include "formulation/exact/lower_bounds.h"

namespace rescueplan::pipeline {
namespace {

double value_of(const AssignmentCost& cost, Objective objective) {
  if (!cost.feasible) return std::numeric_limits<double>::quiet_NaN();
  return objective_value(cost, objective);
}

}  // namespace

Certificate certify(const Instance& instance, const TravelMatrices& geodesic, const CertificateInput& input) {
  Certificate c;
  c.objective = to_string(input.objective);
  c.model = "geodesic";
  c.objective_value = value_of(assignment_cost(instance, geodesic, input.final->assignment), input.objective);
  if (input.proven_optimal_here) {
    c.lower_bound = value_of(assignment_cost(instance, geodesic, input.allocation->assignment), input.objective);
    c.lower_bound_name = "optimum (" + input.proven_by + ")";
  } else {
    exact::LowerBoundOptions options;
    options.objective = input.objective;
    if (std::isfinite(c.objective_value)) options.upper_bound = c.objective_value;
    options.deadline = input.deadline;
    const exact::LowerBoundReport bounds = exact::lower_bounds(instance, geodesic, options);
    c.lower_bound = bounds.best.value;
    c.lower_bound_name = bounds.best.name;
    if (input.extra_bound && (std::isnan(c.lower_bound) || *input.extra_bound > c.lower_bound)) {
      c.lower_bound = *input.extra_bound;
      c.lower_bound_name = input.extra_bound_name;
    }
  }
  c.gap_pct = exact::gap_percent(c.objective_value, c.lower_bound);
  return c;
}

}  // namespace rescueplan::pipeline
