#include "heuristics/memetic/transfer_task.h"

#include "heuristics/memetic/relocate.h"

namespace rescueplan::heuristics::memetic {

std::size_t TransferTask::best_position(const SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv) {
  const std::size_t u = s.route(ru).nodes[i];
  const SearchRoute& b = s.route(rv);
  const DistanceMatrix& m = b.matrix();
  std::size_t best = 0;
  double best_added = m(b.nodes[0], u) + m(u, b.nodes[1]) - b.edge[0];
  for (std::size_t j = 1; j + 1 < b.nodes.size(); ++j) {
    const double added = m(b.nodes[j], u) + m(u, b.nodes[j + 1]) - b.edge[j];
    if (added < best_added) {
      best_added = added;
      best = j;
    }
  }
  return best;
}

double TransferTask::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                              std::size_t rv, double limit) const {
  if (ru == rv) return 0.0;
  return Relocate{}.evaluate(s, ce, ru, i, rv, best_position(s, ru, i, rv), limit);
}

void TransferTask::apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv) const {
  if (ru == rv) return;
  relocate_.apply(s, ru, i, rv, best_position(s, ru, i, rv));
}

}  // namespace rescueplan::heuristics::memetic
