#pragma once
// Internal to the labelling pricer and the route enumeration: what a path pays for branch-and-price's
// subset-row cuts (subset_row_cuts.h). The cuts are non-robust, so a path carries one parity bit per cut (an
// odd visit to its three tasks not yet forgotten) and pays the cut's dual when a visit pairs with an odd
// one. Both searches must charge a path the same, or the enumeration's threshold would not match the bound.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "formulation/exact/labelling_pricer.h"

namespace rescueplan::exact::detail {

// A set of at most 128 subset-row cuts, a bit each.
struct CutBits {
  std::uint64_t word[2] = {0, 0};

  CutBits operator&(const CutBits& o) const { return {{word[0] & o.word[0], word[1] & o.word[1]}}; }
  CutBits operator~() const { return {{~word[0], ~word[1]}}; }
  CutBits& operator&=(const CutBits& o) { return *this = *this & o; }
  CutBits& operator^=(const CutBits& o) {
    word[0] ^= o.word[0];
    word[1] ^= o.word[1];
    return *this;
  }
  bool operator==(const CutBits& o) const { return word[0] == o.word[0] && word[1] == o.word[1]; }
  void set(std::size_t c) { word[c / 64] |= std::uint64_t{1} << (c % 64); }
};

class SubsetRowCharges {
 public:
  SubsetRowCharges() = default;
  // `eligible`: the pricing problem's tasks; the charges are indexed by position in it.
  SubsetRowCharges(const std::vector<SubsetRowDual>* rows, const std::vector<std::size_t>& eligible, std::size_t tasks) {
    if (rows == nullptr) return;
    if (rows->size() > max_subset_rows) throw std::logic_error("pricing: more than 128 subset-row cuts");
    std::vector<int> position(tasks, -1);
    for (std::size_t i = 0; i < eligible.size(); ++i) position[eligible[i]] = static_cast<int>(i);
    mask_.assign(eligible.size(), {});
    memory_.assign(eligible.size(), {});
    for (std::size_t c = 0; c < rows->size(); ++c) {
      const SubsetRowDual& row = (*rows)[c];
      dual_.push_back(row.dual);
      for (std::size_t t : row.tasks)
        if (position[t] >= 0) mask_[static_cast<std::size_t>(position[t])].set(c);
      for (std::size_t i = 0; i < eligible.size(); ++i)
        if (row.memory.empty() || row.memory[eligible[i]]) memory_[i].set(c);
    }
  }

  bool empty() const { return dual_.empty(); }

  double duals(const CutBits& cuts) const {
    double sum = 0.0;
    for (std::size_t w = 0; w < 2; ++w)
      for (std::uint64_t bits = cuts.word[w]; bits != 0; bits &= bits - 1)
        sum += dual_[64 * w + static_cast<std::size_t>(__builtin_ctzll(bits))];
    return sum;
  }

  // A visit to eligible position q: the cuts whose memory q is outside forget their odd visit, and each cut
  // of q whose visit pairs with an odd one charges its dual. Returns the charge (>= 0).
  double visit(CutBits& bits, std::size_t q) const {
    if (mask_.empty()) return 0.0;
    bits &= memory_[q];
    const double charge = duals(bits & mask_[q]);
    bits ^= mask_[q];
    return charge;
  }

 private:
  std::vector<CutBits> mask_;    // by position in `eligible`: the cuts holding it
  std::vector<CutBits> memory_;  // and those whose memory holds it
  std::vector<double> dual_;     // by cut
};

}  // namespace rescueplan::exact::detail
