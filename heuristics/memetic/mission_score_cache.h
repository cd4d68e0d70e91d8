#pragma once
// A fixed-size cache of mission route scores (mission_route.h) by vehicle type and task nodes: the local
// search scores the same short routes again and again (over four in five of its scores on mission-30 repeat
// one it made before), and a look-up costs far less than even an extended best cut. Two-way, with the
// nodes kept in the entry: a collision replaces the less recently used entry, so what it holds changes only how often it
// answers, never what (a score is a pure function of type and nodes). A fixed table, unlike the memo of
// vectors it replaces, allocates nothing per route and is never cleared all at once.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "heuristics/memetic/mission_route.h"

namespace rescueplan::heuristics::memetic {

class MissionScoreCache {
 public:
  static constexpr std::size_t max_nodes = 20;  // longer routes are not kept (rare, and costly to compare)

  explicit MissionScoreCache(unsigned log2_entries = 16);

  // Whether a route can be kept: at most max_nodes nodes, each below 65536.
  static bool keeps(std::span<const std::size_t> nodes);
  static std::uint64_t hash(std::size_t type, std::span<const std::size_t> nodes);

  // The kept score of (type, nodes) with this hash, or nullptr. Only for routes it keeps.
  const MissionRouteScore* find(std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash);
  void insert(std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash, const MissionRouteScore& score);
  // Starts loading the entries find will read: the table is far larger than the caches, and a look-up was
  // mostly a wait for memory.
  void prefetch(std::uint64_t hash) const {
    const char* bucket = reinterpret_cast<const char*>(&entries_[2 * slot(hash)]);
    __builtin_prefetch(bucket);
    __builtin_prefetch(bucket + 64);
    __builtin_prefetch(bucket + 128);
  }

 private:
  struct Entry {
    std::uint64_t hash = 0;
    std::uint32_t type = 0;
    std::uint32_t size = 0;  // nodes; 0: empty (an empty route is never kept)
    std::array<std::uint16_t, max_nodes> nodes{};
    MissionRouteScore score;
  };
  std::size_t slot(std::uint64_t hash) const { return static_cast<std::size_t>(hash >> shift_); }
  static bool same(const Entry& e, std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash);

  unsigned shift_;
  std::vector<Entry> entries_;
};

}  // namespace rescueplan::heuristics::memetic
