#pragma once
// The one tolerance of the payload and range limits. The search (heuristics), the evaluator and the
// validator all decide "within its limit" with within_limit, so that a load or length summed in another
// order (50.00000000000001 kg of demands against a 50 kg payload) is within the limit for all of them or
// for none.

#include <cmath>

namespace rescueplan {

// Relative to the limit: a billionth, far above summation round-off over thousands of terms (about 1e-13)
// and far below anything a vehicle would notice (a micrometre per kilometre).
inline constexpr double kLimitRelativeTolerance = 1e-9;

// value <= limit up to the relative tolerance. An infinite limit admits every value (also +infinity, as
// `value <= limit` does); NaN is never within.
inline bool within_limit(double value, double limit) {
  return value <= limit + kLimitRelativeTolerance * std::abs(limit);
}

}  // namespace rescueplan
