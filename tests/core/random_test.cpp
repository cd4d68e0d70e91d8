// Rng: reproducible from its seed with any standard library, and below(n) uniform in range.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "core/random.h"

namespace rescueplan {
namespace {

TEST(Rng, SameSeedGivesSameSequence) {
  Rng a(12345), b(12345);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next()) << "draw " << i;
}

TEST(Rng, DifferentSeedsGiveDifferentSequences) {
  Rng a(1), b(2);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += a.next() == b.next();
  EXPECT_EQ(equal, 0);
}

// xoshiro256** seeded by four splitmix64 outputs; the values come from an independent implementation of
// the published algorithms, so any change of the generator (or its seeding) shows here.
TEST(Rng, MatchesTheReferenceXoshiro256StarStar) {
  Rng rng(42);
  EXPECT_EQ(rng.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.next(), 0xae17533239e499a1ULL);
}

TEST(Rng, BelowStaysInRange) {
  Rng rng(7);
  for (std::uint64_t n : {1ULL, 2ULL, 3ULL, 7ULL, 10ULL, 1000ULL, (1ULL << 63) + 1ULL, ~0ULL})
    for (int i = 0; i < 2000; ++i) ASSERT_LT(rng.below(n), n) << "n = " << n;
  for (int i = 0; i < 2000; ++i) {
    const int v = rng.below(5);
    ASSERT_GE(v, 0);
    ASSERT_LT(v, 5);
  }
}

// Chi-square of 100000 draws over 10 cells, fixed seed: deterministic, so it cannot flake. With 9 degrees
// of freedom the statistic exceeds 40 with probability below 1e-5; a biased generator lands far above.
TEST(Rng, BelowIsRoughlyUniform) {
  Rng rng(2024);
  constexpr int cells = 10, draws = 100000;
  std::vector<int> counts(cells, 0);
  for (int i = 0; i < draws; ++i) ++counts[static_cast<std::size_t>(rng.below(cells))];
  const double expected = static_cast<double>(draws) / cells;
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 40.0);
}

TEST(Rng, UniformStaysInItsInterval) {
  Rng rng(3);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = rng.uniform(-2.0, 5.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 5.0);
  }
}

TEST(Rng, ShuffleIsAReproduciblePermutation) {
  std::vector<int> a(50), b(50);
  std::iota(a.begin(), a.end(), 0);
  b = a;
  Rng r1(9), r2(9);
  r1.shuffle(a);
  r2.shuffle(b);
  EXPECT_EQ(a, b);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(50);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(sorted, identity);
  EXPECT_NE(a, identity);
}

}  // namespace
}  // namespace rescueplan
