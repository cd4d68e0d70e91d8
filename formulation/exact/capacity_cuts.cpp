#include "formulation/exact/capacity_cuts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace rescueplan::exact::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

class Separator {
 public:
  Separator(const std::vector<double>& flow, const std::vector<double>& demand, double capacity, double min_violation)
      : flow_(flow), demand_(demand), capacity_(capacity), min_violation_(min_violation), n_(demand.size()) {}

  void check(const std::vector<bool>& in_set) {
    double demand = 0.0;
    std::size_t members = 0;
    for (std::size_t t = 0; t < n_; ++t)
      if (in_set[t]) {
        demand += demand_[t];
        ++members;
      }
    if (members == 0) return;
    // Rounded up with a margin: a demand a hair above a multiple of Q from summation must not add a route.
    const double rhs = std::ceil(demand / capacity_ - 1e-9);
    if (rhs < 2.0) return;
    double into = 0.0;
    const std::size_t size = n_ + 1;
    for (std::size_t j = 0; j < n_; ++j) {
      if (!in_set[j]) continue;
      into += flow_[j + 1];  // from the base
      for (std::size_t i = 0; i < n_; ++i)
        if (!in_set[i]) into += flow_[(i + 1) * size + j + 1];
    }
    if (rhs - into <= min_violation_) return;
    if (!seen_.insert(in_set).second) return;
    cuts_.push_back({in_set, rhs, rhs - into});
  }

  // Undirected flow between tasks a and b.
  double edge(std::size_t a, std::size_t b) const {
    const std::size_t size = n_ + 1;
    return flow_[(a + 1) * size + b + 1] + flow_[(b + 1) * size + a + 1];
  }

  void components() {
    std::vector<int> label(n_, -1);
    int next = 0;
    for (std::size_t s = 0; s < n_; ++s) {
      if (label[s] >= 0) continue;
      std::vector<std::size_t> stack{s};
      label[s] = next;
      while (!stack.empty()) {
        const std::size_t a = stack.back();
        stack.pop_back();
        for (std::size_t b = 0; b < n_; ++b)
          if (label[b] < 0 && edge(a, b) > 1e-6) {
            label[b] = next;
            stack.push_back(b);
          }
      }
      ++next;
    }
    for (int c = 0; c < next; ++c) {
      std::vector<bool> in_set(n_);
      for (std::size_t t = 0; t < n_; ++t) in_set[t] = label[t] == c;
      check(in_set);
    }
  }

  // From each task, add the task most tied to the set (ties: the lower index) while any is tied at all.
  void greedy() {
    for (std::size_t seed = 0; seed < n_; ++seed) {
      std::vector<bool> in_set(n_, false);
      in_set[seed] = true;
      std::vector<double> tie(n_, 0.0);
      for (std::size_t b = 0; b < n_; ++b) tie[b] = edge(seed, b);
      for (std::size_t size = 1; size + 1 < n_; ++size) {
        std::size_t best = n_;
        for (std::size_t b = 0; b < n_; ++b)
          if (!in_set[b] && tie[b] > 1e-6 && (best == n_ || tie[b] > tie[best])) best = b;
        if (best == n_) break;
        in_set[best] = true;
        for (std::size_t b = 0; b < n_; ++b) tie[b] += edge(best, b);
        check(in_set);
      }
    }
  }

  // Greedy growth only ever adds the most tied task, so it misses the sets whose demand just passes a
  // multiple of Q, where a rounded cut bites hardest. A tabu search over adding and dropping one task at a
  // time, led by the violation 2 ceil(d(S) / Q) - x(delta(S)) itself (undirected, x(delta(S)) = sum of the
  // degrees in S less twice the flow inside), walks through them; every set it passes is checked exactly.
  void tabu() {
    std::vector<double> degree(n_, 0.0);
    for (std::size_t a = 0; a < n_; ++a) {
      degree[a] = flow_[a + 1] + flow_[(a + 1) * (n_ + 1)];
      for (std::size_t b = 0; b < n_; ++b) degree[a] += edge(a, b);
    }
    const std::size_t iterations = std::min<std::size_t>(3 * n_, 150);
    const std::size_t tenure = std::max<std::size_t>(2, n_ / 8);
    for (std::size_t seed = 0; seed < n_; ++seed) {
      std::vector<bool> in_set(n_, false);
      std::vector<double> tie(n_, 0.0);  // flow between the task and the set
      std::vector<std::size_t> free_at(n_, 0);
      double cut = 0.0, demand = 0.0;
      std::size_t members = 0;
      const auto flip = [&](std::size_t v) {
        const double sign = in_set[v] ? -1.0 : 1.0;
        cut += sign * (degree[v] - 2.0 * tie[v]);
        demand += sign * demand_[v];
        members = in_set[v] ? members - 1 : members + 1;
        in_set[v] = !in_set[v];
        for (std::size_t b = 0; b < n_; ++b) tie[b] += sign * edge(v, b);
      };
      flip(seed);
      for (std::size_t it = 1; it <= iterations; ++it) {
        std::size_t best = n_;
        double best_violation = -inf;
        for (std::size_t v = 0; v < n_; ++v) {
          if (free_at[v] > it) continue;
          if (in_set[v] ? members == 1 : tie[v] <= 1e-6) continue;  // keep the set non-empty and tied
          const double sign = in_set[v] ? -1.0 : 1.0;
          const double after_cut = cut + sign * (degree[v] - 2.0 * tie[v]);
          const double after_demand = demand + sign * demand_[v];
          const double violation = 2.0 * std::ceil(after_demand / capacity_ - 1e-9) - after_cut;
          if (violation > best_violation + 1e-12) {
            best = v;
            best_violation = violation;
          }
        }
        if (best == n_) break;
        flip(best);
        free_at[best] = it + tenure;
        if (best_violation > 2.0 * min_violation_) check(in_set);
      }
    }
  }

  std::vector<CapacityCut> take(std::size_t max_cuts) {
    std::stable_sort(cuts_.begin(), cuts_.end(),
                     [](const CapacityCut& a, const CapacityCut& b) { return a.violation > b.violation; });
    if (cuts_.size() > max_cuts) cuts_.resize(max_cuts);
    return std::move(cuts_);
  }

 private:
  const std::vector<double>& flow_;
  const std::vector<double>& demand_;
  double capacity_, min_violation_;
  std::size_t n_;
  std::set<std::vector<bool>> seen_;
  std::vector<CapacityCut> cuts_;
};

}  // namespace

std::vector<CapacityCut> separate_capacity_cuts(const std::vector<double>& flow, const std::vector<double>& demand_kg,
                                                double capacity_kg, std::size_t max_cuts, double min_violation) {
  if (!(capacity_kg > 0.0) || !std::isfinite(capacity_kg) || demand_kg.size() < 2) return {};
  Separator s(flow, demand_kg, capacity_kg, min_violation);
  s.components();
  s.greedy();
  s.tabu();
  return s.take(max_cuts);
}

int entries_into(const CapacityCut& cut, const std::vector<std::size_t>& route) {
  int entries = 0;
  bool inside = false;  // the base is outside every set
  for (std::size_t t : route) {
    if (cut.in_set[t] && !inside) ++entries;
    inside = cut.in_set[t];
  }
  return entries;
}

}  // namespace rescueplan::exact::detail
