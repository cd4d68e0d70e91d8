#pragma once
// What the exact methods minimise. Each objective breaks its ties by the other one.

#include <optional>
#include <string>

namespace rescueplan::exact {

enum class Objective {
  makespan,  // the longest route duration; ties broken by total distance
  distance,  // the total distance of all routes; ties broken by makespan
};

inline const char* to_string(Objective o) { return o == Objective::makespan ? "makespan" : "distance"; }

inline std::optional<Objective> objective_from_string(const std::string& s) {
  if (s == "makespan") return Objective::makespan;
  if (s == "distance") return Objective::distance;
  return std::nullopt;
}

}  // namespace rescueplan::exact
