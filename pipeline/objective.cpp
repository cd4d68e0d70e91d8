#include "pipeline/objective.h"

namespace rescueplan::pipeline {

const char* to_string(Objective objective) { return objective == Objective::distance ? "distance" : "makespan"; }

std::optional<Objective> objective_from_string(const std::string& name) {
  if (name == "makespan") return Objective::makespan;
  if (name == "distance") return Objective::distance;
  return std::nullopt;
}

heuristics::Objective heuristics_objective(Objective objective) {
  return objective == Objective::distance ? heuristics::Objective::total_distance : heuristics::Objective::makespan;
}

exact::Objective exact_objective(Objective objective) {
  return objective == Objective::distance ? exact::Objective::distance : exact::Objective::makespan;
}

}  // namespace rescueplan::pipeline
