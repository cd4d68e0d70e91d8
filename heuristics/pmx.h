#pragma once
// Partially matched crossover (Goldberg and Lingle 1985) on permutation chromosomes.

#include <cstddef>
#include <utility>

#include "core/random.h"
#include "heuristics/chromosome.h"

namespace rescueplan::heuristics {

// The child that takes `donor`'s genes in [cut_begin, cut_end) and `base`'s elsewhere; a gene of `base` that
// the segment already holds is replaced through the segment's mapping (the PMX repair), so the child is a
// permutation when both parents are permutations of the same genes. Requires cut_begin <= cut_end <= size.
Genes pmx_child(const Genes& base, const Genes& donor, std::size_t cut_begin, std::size_t cut_end);

// Two children with the same random cut points: (p1 with p2's segment, p2 with p1's segment).
std::pair<Genes, Genes> pmx_crossover(const Genes& p1, const Genes& p2, Rng& rng);

}  // namespace rescueplan::heuristics
