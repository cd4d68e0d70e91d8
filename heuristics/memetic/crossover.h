#pragma once
// Ordered crossover (OX) of two giant tours, as in HGS-CVRP: a random slice of the first parent is kept in
// place; the other positions take the second parent's tasks in its order, starting after the slice.

#include <cstddef>
#include <vector>

#include "core/random.h"

namespace rescueplan::heuristics::memetic {

std::vector<std::size_t> order_crossover(const std::vector<std::size_t>& first, const std::vector<std::size_t>& second,
                                         Rng& rng);

}  // namespace rescueplan::heuristics::memetic
