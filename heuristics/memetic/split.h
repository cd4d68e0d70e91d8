#pragma once
// Split (Prins 2004, extended to a heterogeneous fleet with counts): cuts a giant tour (a sequence of task
// nodes) into consecutive routes, each given a vehicle type, at most count_k routes of type k, optimally
// for that sequence. A dynamic programme over (position in the sequence, routes used per type): the state
// space is the product of (min(count_k, n) + 1) over types, the arcs are the segments [i, j) per type.
//
// total_distance: minimises, lexicographically, (sum of route lengths + penalties of the cost evaluator,
//   makespan). Soft: segments may exceed payload (up to twice) or range, at the evaluator's penalty. The
//   lexicographic DP is exact: a prefix with a smaller sum, or an equal sum and a smaller maximum, never
//   leads to a worse completion.
// makespan: minimises, lexicographically, (makespan, total distance) over splits that respect payload and
//   range (hard). Stage 1, a bottleneck DP (max instead of +), gives the least makespan T*; stage 2, the
//   min-sum DP over the segments whose duration is at most T*, the least distance at that makespan. This is
//   the bisection on the makespan threshold done exactly (the threshold is always one segment's duration).
//   When no split respects payload and range, the same two stages run on penalised durations (duration +
//   penalty, stage 1) and penalised lengths (stage 2): a surrogate, not the evaluator's cost.
//
// The DP has (n + 1) x prod_k (min(count_k, n) + 1) labels: 51 million for 1,000 tasks on 320 + 160
// vehicles. Above exact_state_limit labels the same stages run on a DP over tour positions alone, each route
// priced by its type, the prices raised on the types a pass uses beyond their count (a Lagrangian search);
// the bottleneck stage bisects the threshold with that test. Linear in n (times the passes); keeps every
// count but is not always optimal for the tour.

#include <optional>
#include <span>
#include <vector>

#include "heuristics/memetic/cost_evaluator.h"
#include "heuristics/memetic/search_data.h"

namespace rescueplan::heuristics::memetic {

// Task nodes per vehicle (the first routes of a type go to its first vehicles). Empty optional when no
// split exists at all (a task no vehicle can reach, or fewer vehicles than a payload-soft split needs).
inline constexpr std::size_t default_exact_split_labels = std::size_t{1} << 18;

// `route_caps` (one per type, or empty): at most that many routes of each type, within its count.
std::optional<std::vector<std::vector<std::size_t>>> split_giant_tour(const SearchData& data, const CostEvaluator& ce,
                                                                      std::span<const std::size_t> tour,
                                                                      std::size_t exact_state_limit = default_exact_split_labels,
                                                                      std::span<const std::size_t> route_caps = {});

}  // namespace rescueplan::heuristics::memetic
