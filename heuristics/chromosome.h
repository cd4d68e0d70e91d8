#pragma once
// The paper's chromosome: one permutation of the tasks split into vehicles by delimiters,
// [U1: T1,T3,T5 | U2: T2,T6 | G1: T4,T7]. Genes 0..n-1 are tasks; genes n..n+V-2 are the V-1 delimiters, so a
// chromosome is a permutation of 0..n+V-2 and PMX keeps it one. Route k holds the tasks between delimiter
// k-1 and delimiter k, whatever the delimiters' labels.

#include <cstddef>
#include <span>
#include <vector>

#include "core/random.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {

using Genes = std::vector<std::size_t>;

// Route 0, delimiter n, route 1, delimiter n+1, ... Requires routes.size() >= 1.
Genes encode_routes(const Routes& routes, std::size_t num_tasks);

// Splits at every gene >= num_tasks; always returns num_vehicles routes.
Routes decode_genes(std::span<const std::size_t> genes, std::size_t num_tasks, std::size_t num_vehicles);

// A uniformly random chromosome for n tasks and V vehicles.
Genes random_genes(std::size_t num_tasks, std::size_t num_vehicles, Rng& rng);

// Whether `genes` is a permutation of 0..size-1.
bool is_permutation(std::span<const std::size_t> genes);

}  // namespace rescueplan::heuristics
