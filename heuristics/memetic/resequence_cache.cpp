#include "heuristics/memetic/resequence_cache.h"

#include <algorithm>
#include <stdexcept>

namespace rescueplan::heuristics::memetic {

ResequenceCache::ResequenceCache(unsigned log2_buckets) : shift_(64 - log2_buckets) {
  if (log2_buckets < 1 || log2_buckets > 30) throw std::invalid_argument("ResequenceCache: 1 to 30 bits of buckets");
}

bool ResequenceCache::keeps(std::span<const std::size_t> nodes) {
  if (nodes.empty() || nodes.size() > max_nodes) return false;
  return std::all_of(nodes.begin(), nodes.end(), [](std::size_t x) { return x <= 0xffff; });
}

std::uint64_t ResequenceCache::hash(std::size_t type, std::span<const std::size_t> nodes) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ type;
  for (std::size_t x : nodes) h = (h ^ x) * 0x100000001b3ull + (h >> 29);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 29;
  return h;
}

bool ResequenceCache::same(const Entry& e, std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash) {
  if (e.hash != hash || e.size != nodes.size() || e.type != type) return false;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (e.nodes[k] != nodes[k]) return false;
  return true;
}

bool ResequenceCache::find(std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash,
                           std::vector<std::size_t>& order) {
  if (entries_.empty()) {
    ++misses_;
    return false;
  }
  Entry* bucket = &entries_[2 * slot(hash)];
  if (!same(bucket[0], type, nodes, hash)) {
    if (!same(bucket[1], type, nodes, hash)) {
      ++misses_;
      return false;
    }
    std::swap(bucket[0], bucket[1]);  // the most recently used first, so that an insertion replaces the other
  }
  ++hits_;
  order.resize(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) order[k] = nodes[bucket[0].order[k]];
  return true;
}

void ResequenceCache::insert(std::size_t type, std::span<const std::size_t> nodes, std::uint64_t hash,
                             std::span<const std::size_t> order) {
  if (order.size() != nodes.size()) throw std::invalid_argument("ResequenceCache: the order is not of the nodes");
  if (entries_.empty()) entries_.resize(std::size_t{2} << (64 - shift_));
  Entry* bucket = &entries_[2 * slot(hash)];
  bucket[1] = bucket[0];
  Entry& e = bucket[0];
  e.hash = hash;
  e.type = static_cast<std::uint32_t>(type);
  e.size = static_cast<std::uint32_t>(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    e.nodes[k] = static_cast<std::uint16_t>(nodes[k]);
    const auto at = std::find(nodes.begin(), nodes.end(), order[k]);
    if (at == nodes.end()) throw std::invalid_argument("ResequenceCache: the order is not of the nodes");
    e.order[k] = static_cast<std::uint8_t>(at - nodes.begin());
  }
}

}  // namespace rescueplan::heuristics::memetic
