#include "heuristics/memetic/mission_score_cache.h"

namespace rescueplan::heuristics::memetic {

MissionScoreCache::MissionScoreCache(unsigned log2_entries)
    : shift_(64 - log2_entries), entries_(std::size_t{2} << log2_entries) {}

bool MissionScoreCache::keeps(std::span<const std::size_t> nodes) {
  if (nodes.empty() || nodes.size() > max_nodes) return false;
  for (std::size_t x : nodes)
    if (x > 0xffff) return false;
  return true;
}

std::uint64_t MissionScoreCache::hash(std::size_t type, std::span<const std::size_t> nodes) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ type;
  for (std::size_t x : nodes) h = (h ^ x) * 0x100000001b3ull + (h >> 29);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 29;
  return h;
}

bool MissionScoreCache::same(const Entry& e, std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash) {
  if (e.hash != hash || e.size != nodes.size() || e.type != type) return false;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (e.nodes[k] != nodes[k]) return false;
  return true;
}

const MissionRouteScore* MissionScoreCache::find(std::size_t type, std::span<const std::size_t> nodes,
                                                 std::uint64_t hash) {
  Entry* bucket = &entries_[2 * slot(hash)];
  if (same(bucket[0], type, nodes, hash)) return &bucket[0].score;
  if (!same(bucket[1], type, nodes, hash)) return nullptr;
  std::swap(bucket[0], bucket[1]);  // the most recently used first, so that an insertion replaces the other
  return &bucket[0].score;
}

void MissionScoreCache::insert(std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash,
                               const MissionRouteScore& score) {
  Entry* bucket = &entries_[2 * slot(hash)];
  bucket[1] = bucket[0];
  Entry& e = bucket[0];
  e.hash = hash;
  e.type = static_cast<std::uint32_t>(type);
  e.size = static_cast<std::uint32_t>(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) e.nodes[k] = static_cast<std::uint16_t>(nodes[k]);
  e.score = score;
}

}  // namespace rescueplan::heuristics::memetic
