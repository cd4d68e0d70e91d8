#pragma once
// The certificate a plan carries (formulation/plan.h, docs/formats.md): the allocation's objective in the
// geodesic model beside the best proof about the optimum there, the exact DP's optimum where it ran, else the
// best valid lower bound.

#include <chrono>
#include <optional>
#include <string>

#include "formulation/assignment.h"
#include "formulation/instance.h"
#include "formulation/plan.h"
#include "formulation/travel_matrices.h"
#include "formulation/objective.h"

namespace rescueplan::pipeline {

struct CertificateInput {
  Objective objective = Objective::makespan;
  const SolveResult* allocation = nullptr;  // the allocation's result, before sequencing
  const SolveResult* final = nullptr;       // after sequencing: the routes the plan follows
  // `allocation` is a proven optimum under the geodesic matrices, by the method named (the DP or B&P).
  bool proven_optimal_here = false;
  std::string proven_by = "exact DP";
  std::optional<double> extra_bound;  // a further valid bound under the geodesic matrices (CBC's, B&P's), if any
  std::string extra_bound_name = "milp-cbc best bound";
  // When given, the lower bounds stop there (exact::LowerBoundOptions::deadline): the certificate carries
  // the best bound finished by then, or none (NaN) when none was.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
};

// `geodesic` must be the geodesic matrices of `instance`.
Certificate certify(const Instance& instance, const TravelMatrices& geodesic, const CertificateInput& input);

}  // namespace rescueplan::pipeline
