#pragma once
// The arc of directions, seen from the base, that a route's tasks span: SWAP* (swap_star.h) only pairs routes
// whose arcs overlap, as Vidal (2022) does, since an exchange between routes on opposite sides of the base
// rarely pays and the pairs of all routes are quadratic in the fleet. Angles are in 1/65536 of a turn
// (SearchData::angle), so the arithmetic modulo a turn is exact on integers.

namespace rescueplan::heuristics::memetic {

class CircleSector {
 public:
  static constexpr int turn = 65536;

  // The sector of a single direction.
  explicit CircleSector(int angle) : start_(wrap(angle)), end_(wrap(angle)) {}

  bool contains(int angle) const { return wrap(angle - start_) <= width(); }
  // Grows the sector to hold `angle`, on the side that keeps it narrower.
  void extend(int angle) {
    if (contains(angle)) return;
    if (wrap(angle - end_) <= wrap(start_ - angle)) end_ = wrap(angle);
    else start_ = wrap(angle);
  }
  // Two arcs overlap when either one's start lies inside the other.
  friend bool overlap(const CircleSector& a, const CircleSector& b) { return a.contains(b.start_) || b.contains(a.start_); }

  int start() const { return start_; }
  int width() const { return wrap(end_ - start_); }

 private:
  static int wrap(int angle) { return ((angle % turn) + turn) % turn; }
  int start_, end_;  // counter-clockwise from start_ to end_
};

}  // namespace rescueplan::heuristics::memetic
