#include "pipeline/plan_status.h"

#include <fmt/format.h>

namespace rescueplan::pipeline {
namespace {
constexpr const char* kByValidator = "the validator found ";
}

validation::ValidationReport apply_validation(const Instance& instance, Plan& plan) {
  validation::ValidationReport report = validation::validate_plan(instance, plan);
  plan.violations = report.violations;
  const bool flagged_before = plan.status == PlanStatus::infeasible && plan.reason.starts_with(kByValidator);
  if (!report.valid() && (plan.status == PlanStatus::optimal || plan.status == PlanStatus::feasible || flagged_before)) {
    plan.status = PlanStatus::infeasible;
    plan.reason = fmt::format("{}{} violation(s): {}", kByValidator, report.violations.size(),
                              validation::format_violation(report.violations.front()));
  } else if (report.valid() && flagged_before) {
    plan.status = PlanStatus::feasible;
    plan.reason.clear();
  }
  return report;
}

}  // namespace rescueplan::pipeline
