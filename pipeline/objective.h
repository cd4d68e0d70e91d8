#pragma once
// What the pipeline minimises, and its translation into the heuristics' and the exact side's own enums:
// the one place of the pipeline that names them (objective.cpp).

#include <optional>
#include <string>

#include "formulation/exact/objective.h"
#include "heuristics/fitness.h"

namespace rescueplan::pipeline {

enum class Objective { makespan, distance };

const char* to_string(Objective objective);
std::optional<Objective> objective_from_string(const std::string& name);

heuristics::Objective heuristics_objective(Objective objective);
exact::Objective exact_objective(Objective objective);

}  // namespace rescueplan::pipeline
