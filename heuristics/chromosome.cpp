#include "heuristics/chromosome.h"

#include <numeric>

namespace rescueplan::heuristics {

Genes encode_routes(const Routes& routes, std::size_t num_tasks) {
  Genes genes;
  std::size_t delimiter = num_tasks;
  for (std::size_t v = 0; v < routes.size(); ++v) {
    if (v > 0) genes.push_back(delimiter++);
    genes.insert(genes.end(), routes[v].begin(), routes[v].end());
  }
  return genes;
}

Routes decode_genes(std::span<const std::size_t> genes, std::size_t num_tasks, std::size_t num_vehicles) {
  Routes routes(num_vehicles);
  std::size_t v = 0;
  for (std::size_t g : genes) {
    if (g >= num_tasks) {
      if (v + 1 < num_vehicles) ++v;
    } else {
      routes[v].push_back(g);
    }
  }
  return routes;
}

Genes random_genes(std::size_t num_tasks, std::size_t num_vehicles, Rng& rng) {
  Genes genes(num_tasks + (num_vehicles > 0 ? num_vehicles - 1 : 0));
  std::iota(genes.begin(), genes.end(), std::size_t{0});
  rng.shuffle(genes);
  return genes;
}

bool is_permutation(std::span<const std::size_t> genes) {
  std::vector<bool> seen(genes.size(), false);
  for (std::size_t g : genes) {
    if (g >= genes.size() || seen[g]) return false;
    seen[g] = true;
  }
  return true;
}

}  // namespace rescueplan::heuristics
