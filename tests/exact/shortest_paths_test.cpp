// The bounds' shortest-path closure (formulation/exact/bound_types.h), tiled for the cache, against the
// plain Floyd-Warshall loop on sizes around the tile width, with unreachable pairs and asymmetric costs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/random.h"
#include "formulation/exact/bound_types.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

DistanceMatrix plain_floyd_warshall(DistanceMatrix m) {
  const std::size_t n = m.size();
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) m(i, j) = std::min(m(i, j), m(i, k) + m(k, j));
  return m;
}

TEST(ShortestPaths, TiledClosureEqualsThePlainLoop) {
  Rng rng(5);
  for (std::size_t n : {1u, 2u, 7u, 63u, 64u, 65u, 130u, 200u}) {
    DistanceMatrix m(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        m(i, j) = i == j ? 0.0 : rng.bernoulli(0.1) ? inf : rng.uniform(1.0, 1000.0);
    const DistanceMatrix tiled = detail::shortest_paths(m), plain = plain_floyd_warshall(m);
    int lowered = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        if (std::isinf(plain(i, j))) {
          EXPECT_TRUE(std::isinf(tiled(i, j))) << n << ": " << i << "," << j;
          continue;
        }
        EXPECT_NEAR(tiled(i, j), plain(i, j), 1e-12 * plain(i, j)) << n << ": " << i << "," << j;
        lowered += plain(i, j) < m(i, j);
        for (std::size_t k = 0; k < n; k += 7)  // closed: the triangle inequality, up to rounding
          EXPECT_LE(tiled(i, j), tiled(i, k) + tiled(k, j) + 1e-9);
      }
    if (n >= 7) {
      EXPECT_GT(lowered, 0) << n;  // the closure had work to do
    }
  }
}

}  // namespace
}  // namespace rescueplan::exact
