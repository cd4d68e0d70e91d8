#include "heuristics/pmx.h"

#include <limits>
#include <stdexcept>

namespace rescueplan::heuristics {

Genes pmx_child(const Genes& base, const Genes& donor, std::size_t cut_begin, std::size_t cut_end) {
  if (base.size() != donor.size() || cut_begin > cut_end || cut_end > base.size())
    throw std::invalid_argument("pmx_child: parents of different sizes or cut points out of range");
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  // Where each gene sits inside the donor's segment (none when outside).
  std::vector<std::size_t> in_segment(base.size(), none);
  for (std::size_t i = cut_begin; i < cut_end; ++i) in_segment[donor[i]] = i;
  Genes child(base.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    if (i >= cut_begin && i < cut_end) {
      child[i] = donor[i];
      continue;
    }
    std::size_t g = base[i];
    // Follow the mapping donor[j] -> base[j] until the gene is not in the segment; it ends because the map is
    // a bijection between the two segments' gene sets.
    while (in_segment[g] != none) g = base[in_segment[g]];
    child[i] = g;
  }
  return child;
}

std::pair<Genes, Genes> pmx_crossover(const Genes& p1, const Genes& p2, Rng& rng) {
  const std::size_t n = p1.size();
  if (n < 2) return {p1, p2};
  std::size_t a = rng.below(static_cast<std::uint64_t>(n + 1));
  std::size_t b = rng.below(static_cast<std::uint64_t>(n + 1));
  if (a > b) std::swap(a, b);
  return {pmx_child(p1, p2, a, b), pmx_child(p2, p1, a, b)};
}

}  // namespace rescueplan::heuristics
