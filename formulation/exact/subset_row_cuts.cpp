#include "formulation/exact/subset_row_cuts.h"

#include <algorithm>
#include <set>

namespace rescueplan::exact::detail {

namespace {

bool in_cut(const std::array<std::size_t, 3>& tasks, std::size_t t) { return t == tasks[0] || t == tasks[1] || t == tasks[2]; }

// The tasks between the visits to S that the unlimited cut pairs (the first with the second, the third with
// the fourth, ...), added to `memory`.
void remember_pairs(const std::array<std::size_t, 3>& tasks, const std::vector<std::size_t>& route, std::vector<bool>& memory) {
  std::size_t open = route.size();  // position of an unpaired visit, or none
  for (std::size_t k = 0; k < route.size(); ++k) {
    if (!in_cut(tasks, route[k])) continue;
    if (open == route.size()) {
      open = k;
    } else {
      for (std::size_t between = open + 1; between < k; ++between) memory[route[between]] = true;
      open = route.size();
    }
  }
}

}  // namespace

int subset_row_coefficient(const std::array<std::size_t, 3>& tasks, const std::vector<bool>& memory,
                           const std::vector<std::size_t>& route) {
  int pairs = 0;
  bool odd = false;
  for (std::size_t t : route) {
    if (in_cut(tasks, t)) {
      pairs += odd ? 1 : 0;
      odd = !odd;
    } else if (!memory.empty() && !memory[t]) {
      odd = false;  // left the memory: the odd visit is forgotten
    }
  }
  return pairs;
}

std::vector<SubsetRowCut> separate_subset_row_cuts(const std::vector<WeightedRoute>& routes, std::size_t n,
                                                   const std::vector<std::array<std::size_t, 3>>& existing,
                                                   std::size_t max_cuts, double min_violation) {
  std::vector<SubsetRowCut> out;
  if (n < 3 || max_cuts == 0) return out;
  // Every triple's left-hand side, summed route by route over the triples that hold two or more of its
  // distinct tasks: n^3 entries, which is why branch-and-price separates them only up to 100 tasks.
  const auto index = [n](std::size_t a, std::size_t b, std::size_t c) { return (a * n + b) * n + c; };
  std::vector<double> lhs(n * n * n, 0.0);
  std::vector<char> on_route(n, 0);
  for (const WeightedRoute& r : routes) {
    if (r.value <= 1e-9) continue;
    std::vector<std::size_t> distinct = *r.tasks;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    for (std::size_t t : distinct) on_route[t] = 1;
    for (std::size_t i = 0; i < distinct.size(); ++i)
      for (std::size_t j = i + 1; j < distinct.size(); ++j) {
        const std::size_t a = distinct[i], b = distinct[j];
        for (std::size_t k = 0; k < n; ++k) {
          if (k == a || k == b) continue;
          if (on_route[k] && k < b) continue;  // all three on the route: counted once, from its two smallest
          std::array<std::size_t, 3> s{a, b, k};
          std::sort(s.begin(), s.end());
          lhs[index(s[0], s[1], s[2])] += r.value;
        }
      }
    for (std::size_t t : distinct) on_route[t] = 0;
  }
  const std::set<std::array<std::size_t, 3>> held(existing.begin(), existing.end());
  std::vector<SubsetRowCut> candidates;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        if (lhs[index(a, b, c)] <= 1.0 + min_violation) continue;
        const std::array<std::size_t, 3> s{a, b, c};
        if (held.count(s) != 0) continue;
        // The memory that keeps every pair the unlimited cut counts on these routes, then the exact
        // left-hand side with it (repeated visits of ng-routes included): a cut is returned only when the
        // solution really breaks it.
        std::vector<bool> memory(n, false);
        for (std::size_t t : s) memory[t] = true;
        for (const WeightedRoute& r : routes)
          if (r.value > 1e-9) remember_pairs(s, *r.tasks, memory);
        double exact = 0.0;
        for (const WeightedRoute& r : routes)
          if (r.value > 1e-9) exact += r.value * subset_row_coefficient(s, memory, *r.tasks);
        if (exact > 1.0 + min_violation) candidates.push_back({s, std::move(memory), exact - 1.0});
      }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const SubsetRowCut& x, const SubsetRowCut& y) { return x.violation > y.violation; });
  if (candidates.size() > max_cuts) candidates.resize(max_cuts);
  return candidates;
}

}  // namespace rescueplan::exact::detail
