#include "heuristics/memetic/or_opt.h"

#include <algorithm>
#include <array>
#include <span>

namespace rescueplan::heuristics::memetic {

void OrOpt::apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t length, std::size_t rv,
                  std::size_t j, bool reversed) const {
  if (!valid(s, ru, i, length, rv, j)) return;
  std::vector<std::size_t>& ta = ta_;
  s.tasks_of(ru, ta);
  const auto from = ta.begin() + static_cast<std::ptrdiff_t>(i - 1);
  std::array<std::size_t, 3> kept{};  // the segment; lengths 2 and 3 are tried, and no more fits
  std::vector<std::size_t> longer;
  std::span<std::size_t> segment;
  if (length <= kept.size()) {
    std::copy(from, from + static_cast<std::ptrdiff_t>(length), kept.begin());
    segment = std::span(kept).first(length);
  } else {
    longer.assign(from, from + static_cast<std::ptrdiff_t>(length));
    segment = longer;
  }
  if (reversed) std::reverse(segment.begin(), segment.end());
  ta.erase(from, from + static_cast<std::ptrdiff_t>(length));
  if (ru == rv) {
    const std::size_t at = j < i ? j : j - length;  // after the node that was at position j
    ta.insert(ta.begin() + static_cast<std::ptrdiff_t>(at), segment.begin(), segment.end());
    s.set_route(ru, ta);
    return;
  }
  std::vector<std::size_t>& tb = tb_;
  s.tasks_of(rv, tb);
  tb.insert(tb.begin() + static_cast<std::ptrdiff_t>(j), segment.begin(), segment.end());
  s.set_route(ru, ta);
  s.set_route(rv, tb);
}

}  // namespace rescueplan::heuristics::memetic
