#pragma once
// The codes the validator reports. A plan file carries a violation's code as a string (docs/formats.md,
// docs/validation.md), and plans from other tools may carry codes of their own, so Violation::code stays a
// string; code outside the validator asks `has_code(v, ViolationCode::...)` instead of comparing names.

#include <optional>
#include <string_view>

#include "formulation/plan.h"

namespace rescueplan::validation {

enum class ViolationCode {
  task_missing,
  task_duplicated,
  task_unknown,
  vehicle_unknown,
  vehicle_reused,
  payload_exceeded,
  range_exceeded,
  path_not_at_base,
  task_not_on_path,
  out_of_bounds,
  clearance,
  curvature,
  summary_mismatch,
  times_invalid,
  deadline_missed,    // a task reached after its deadline
  sorties_exceeded,   // more sorties than the vehicle's type may fly
  sortie_not_closed,  // the path does not return to the base between two sorties
  sorties_invalid,    // the route's sorties do not concatenate to its tasks
  arrivals_mismatch,  // the reported arrivals are not the recomputed ones
  task_before_release,  // a task reached before its release, or before the event that made it known (--events)
  moves_after_loss,     // a lost vehicle's route goes on after it was lost
  supplies_not_aboard,  // (--events) a new task served on a sortie that left before it was known, without spare supplies
  separation,  // a warning, never a violation
};

// The code's name as written in plans and in `validate --json` ("range-exceeded", ...).
std::string_view to_string(ViolationCode code);

// The code with this name; nothing for a name the validator does not report.
std::optional<ViolationCode> violation_code(std::string_view name);

inline bool has_code(const Violation& v, ViolationCode code) { return v.code == to_string(code); }

}  // namespace rescueplan::validation
