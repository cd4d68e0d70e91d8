#pragma once
// Internal to the labelling pricer and the route enumeration: one leg of a path to a task, checked the same
// way by both, so that the enumeration lists exactly the routes the pricer prices and the threshold argument
// (docs/exact.md, "Route enumeration") holds.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "formulation/exact/labelling_pricer.h"

namespace rescueplan::exact::detail {

// Limits are checked loosely (1e-9 relative): a route the plan's evaluator accepts must never be cut here,
// whatever the order of the additions; a looser pricer only prices a larger set, so the bound stays valid.
inline bool within(double value, double limit) { return value <= limit + 1e-9 * std::max(1.0, std::abs(limit)); }

// The problem's penalty on the arc between node indices (0 the base, t + 1 task t); +infinity forbids it.
inline double arc_penalty_of(const PricingProblem& p, std::size_t from, std::size_t to) {
  return p.arc_penalty == nullptr ? 0.0 : (*p.arc_penalty)[from * (p.tasks->size() + 1) + to];
}

// From node `at` to eligible task `task` (0-based): the label's load, length and time (leaving the task, its
// service done) after the leg, and the arrival there (no earlier than the task's release). False when the
// leg, or every way back to the base, is missing or forbidden, or when the payload, the task's deadline, the
// range or the duration limit breaks (the way back measured by the closed matrix where the problem has one).
template <class Label>
bool take_leg(const PricingProblem& p, std::size_t at, std::size_t task, Label& l, double& arrival) {
  const Task& t = (*p.tasks)[task];
  const std::size_t to = task + 1;
  const double leg = (*p.matrix)(at, to);
  const double back = (p.return_lengths != nullptr ? *p.return_lengths : *p.matrix)(to, 0);
  if (!std::isfinite(leg) || !std::isfinite(back) || arc_penalty_of(p, at, to) == std::numeric_limits<double>::infinity())
    return false;
  l.load_kg += t.demand_kg;
  l.length_m += leg;
  // Early for the task's release, the vehicle waits there: the arrival (service start) is the release. Every
  // time stays a non-decreasing function of the label's time, so dominance on time is unchanged.
  arrival = std::max(l.time_s + leg / p.speed_mps, t.release_s);
  l.time_s = arrival + t.service_time_s;
  return within(l.load_kg, p.payload_kg) && within(arrival, t.deadline_s) && within(l.length_m + back, p.range_m) &&
         within(l.time_s + back / p.speed_mps, p.duration_limit_s);
}

}  // namespace rescueplan::exact::detail
