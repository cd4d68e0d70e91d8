#pragma once
// A giant tour built by nearest neighbours: from a random task, the nearest unvisited task among the granular
// neighbours, else the next unvisited task of a random order. O(tasks x neighbours), and its split is close
// enough to a local optimum that the search from it takes a third of the time of one from a random tour at
// 1,000 tasks, so the first offspring comes sooner (docs/heuristics.md, "Memetic").

#include <cstddef>
#include <vector>

#include "core/random.h"
#include "heuristics/memetic/search_data.h"

namespace rescueplan::heuristics::memetic {

// Task nodes 1..num_tasks, each once.
std::vector<std::size_t> nearest_neighbour_tour(const SearchData& data, Rng& rng);

}  // namespace rescueplan::heuristics::memetic
