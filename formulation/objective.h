#pragma once
// What every method minimises (heuristics and exact alike). Each objective breaks its ties by the other.

#include <optional>
#include <string_view>

namespace rescueplan {

enum class Objective {
  makespan,  // the paper's Eq. (3): the longest route duration, seconds; ties broken by total distance
  distance,  // the paper's Eq. (5): the total length of all routes, metres; ties broken by makespan
  latency,   // the sum over tasks of priority x arrival time, seconds (docs/formats.md, "Medical mission
             // fields"): the cumulative objective of a rescue, where who waits matters; ties broken by makespan
};

// "makespan" / "distance" / "latency": the names of the command line's --objective and of the method records.
inline const char* to_string(Objective o) {
  switch (o) {
    case Objective::makespan: return "makespan";
    case Objective::distance: return "distance";
    case Objective::latency: return "latency";
  }
  return "makespan";
}

inline std::optional<Objective> objective_from_string(std::string_view s) {
  if (s == "makespan") return Objective::makespan;
  if (s == "distance") return Objective::distance;
  if (s == "latency") return Objective::latency;
  return std::nullopt;
}

}  // namespace rescueplan
