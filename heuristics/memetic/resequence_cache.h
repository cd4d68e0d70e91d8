#pragma once
// A fixed-size cache of ResequenceRoute's Held-Karp orders (resequence_route.h) by vehicle type and the
// route's task nodes in their current order. The memetic resequences every short route at the end of every
// local search, and most of those routes come unchanged from a parent, so the same (type, nodes) is solved
// again and again (measured on X-n401-k29: Held-Karp was about 9 % of the search's time).
// Keyed by the order, not by the sorted task set: among tours of equal length exact::held_karp returns the
// one its input order reaches first, so the same set in another order may get another optimal order, and
// the search would then leave its trajectory. Two-way, with the nodes kept in the entry and compared in full
// on a hit: a collision replaces the less recently used entry, so what the cache holds changes only how
// often it answers, never what (the order is a pure function of the matrix, which the type fixes, and the
// nodes). The table is allocated on the first insertion and never grows. Not thread-safe: one per search.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rescueplan::heuristics::memetic {

class ResequenceCache {
 public:
  static constexpr std::size_t max_nodes = 16;  // longer routes are not kept (held_karp_max_tasks is 10)

  explicit ResequenceCache(unsigned log2_buckets = 14);  // 2 entries of 64 bytes per bucket: 2 MB

  // Whether a route can be kept: 1 to max_nodes nodes, each below 65536.
  static bool keeps(std::span<const std::size_t> nodes);
  static std::uint64_t hash(std::size_t type, std::span<const std::size_t> nodes);

  // The kept order of (type, nodes) into `order` (the nodes in visiting order); false when not kept.
  // Only for routes it keeps.
  bool find(std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash, std::vector<std::size_t>& order);
  // `order`: a permutation of `nodes`.
  void insert(std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash,
              std::span<const std::size_t> order);

  std::int64_t hits() const { return hits_; }
  std::int64_t misses() const { return misses_; }

 private:
  struct Entry {
    std::uint64_t hash = 0;
    std::uint32_t type = 0;
    std::uint32_t size = 0;  // nodes; 0: empty (an empty route is never kept)
    std::array<std::uint16_t, max_nodes> nodes{};
    std::array<std::uint8_t, max_nodes> order{};  // positions into nodes, in visiting order
  };
  std::size_t slot(std::uint64_t hash) const { return static_cast<std::size_t>(hash >> shift_); }
  static bool same(const Entry& e, std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash);

  unsigned shift_;
  std::vector<Entry> entries_;
  std::int64_t hits_ = 0, misses_ = 0;
};

}  // namespace rescueplan::heuristics::memetic
