#pragma once
// The compact MILP of milp.h as CBC's input, and its solution read back as routes: the first and last steps
// of solve_milp (docs/exact.md, "Compact MILP"). Internal to rescueplan::exact.

#include <OsiClpSolverInterface.hpp>
#include <cstddef>
#include <vector>

#include "formulation/assignment.h"
#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct MilpArc {
  std::size_t type_slot, from, to;  // matrix indices, 0 the base
  int column;
  double length_m;  // by the type's matrix
};

struct MilpModel {
  OsiClpSolverInterface lp;       // minimises `objective`
  std::vector<std::size_t> types;  // the vehicle types that take part (count > 0), by slot
  std::vector<MilpArc> arcs;
  int makespan_column = -1;
};

// Whether the model times each route from its type's ready time and bounds each task's time by its release
// (the waiting model): with release times, or for makespan with types ready at different times. Otherwise it
// times routes from 0 as it always has (a common ready time shifts every finish alike; the distance does not
// depend on it), which keeps those models, and CBC's runs on them, as they were.
bool milp_times_from_ready(const Instance& instance, Objective objective);

MilpModel build_milp_model(const Instance& instance, const TravelMatrices& travel, Objective objective);

// The same model minimising the other objective with the first held at or below `held` (its optimum plus a
// tolerance): the tie-break phase.
OsiClpSolverInterface tie_break_model(const MilpModel& model, Objective first, double held);

// The routes of a solution vector x (one per vehicle; the first vehicles of a type take its routes).
std::vector<std::vector<std::size_t>> milp_routes(const MilpModel& model, const Instance& instance,
                                                  const std::vector<double>& x);

}  // namespace rescueplan::exact
