#include "heuristics/chromosome.h"

#include <gtest/gtest.h>

#include "heuristics/pmx.h"
#include "heuristics/random_keys.h"

namespace rescueplan::heuristics {
namespace {

TEST(Chromosome, DecodesThePapersExample) {
  // [U1: T1,T3,T5 | U2: T2,T6 | G1: T4,T7] with 0-based tasks and delimiters 7, 8.
  const Genes genes{0, 2, 4, 7, 1, 5, 8, 3, 6};
  const Routes routes = decode_genes(genes, 7, 3);
  EXPECT_EQ(routes, (Routes{{0, 2, 4}, {1, 5}, {3, 6}}));
  EXPECT_EQ(encode_routes(routes, 7), genes);
}

TEST(Chromosome, DelimiterLabelsDoNotMatterAndEmptyRoutesSurvive) {
  const Genes genes{8, 3, 7, 7 + 2, 0, 1, 2};  // delimiters 8, 7, 9 in any order; first and third route empty
  EXPECT_EQ(decode_genes(genes, 4, 4), (Routes{{}, {3}, {}, {0, 1, 2}}));
  EXPECT_EQ(decode_genes(Genes{}, 0, 2), (Routes{{}, {}}));
}

TEST(Chromosome, RandomGenesArePermutations) {
  Rng rng(7);
  for (int k = 0; k < 50; ++k) {
    const Genes g = random_genes(15, 15, rng);
    EXPECT_EQ(g.size(), 29u);
    EXPECT_TRUE(is_permutation(g));
    std::size_t tasks = 0;
    for (const auto& r : decode_genes(g, 15, 15)) tasks += r.size();
    EXPECT_EQ(tasks, 15u);
  }
}

TEST(Pmx, TextbookExample) {
  // Cut [3, 7): the child keeps p2's 1 8 2 6; p1's 1 -> 3 and 2 -> 5 and 8 -> 4 through the mapping.
  const Genes p1{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const Genes p2{4, 3, 7, 1, 8, 2, 6, 5, 0};
  EXPECT_EQ(pmx_child(p1, p2, 3, 7), (Genes{0, 3, 5, 1, 8, 2, 6, 7, 4}));
  EXPECT_EQ(pmx_child(p1, p2, 0, 0), p1);
  EXPECT_EQ(pmx_child(p1, p2, 0, 9), p2);
}

TEST(Pmx, ChildrenArePermutationsForAnyCut) {
  Rng rng(11);
  for (int k = 0; k < 500; ++k) {
    const Genes p1 = random_genes(20, 8, rng), p2 = random_genes(20, 8, rng);
    const auto [c1, c2] = pmx_crossover(p1, p2, rng);
    ASSERT_TRUE(is_permutation(c1));
    ASSERT_TRUE(is_permutation(c2));
  }
  for (std::size_t a = 0; a <= 6; ++a)
    for (std::size_t b = a; b <= 6; ++b) {
      const Genes c = pmx_child({5, 4, 3, 2, 1, 0}, {0, 2, 4, 1, 3, 5}, a, b);
      EXPECT_TRUE(is_permutation(c)) << a << "," << b;
    }
}

TEST(RandomKeys, StableArgsort) {
  const std::vector<double> keys{0.7, 0.1, 0.4};
  EXPECT_EQ(decode_random_keys(keys), (std::vector<std::size_t>{1, 2, 0}));
  const std::vector<double> ties{0.5, 0.2, 0.5, 0.2};
  EXPECT_EQ(decode_random_keys(ties), (std::vector<std::size_t>{1, 3, 0, 2}));
  const std::vector<double> id = identity_keys(5);
  EXPECT_EQ(decode_random_keys(id), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

}  // namespace
}  // namespace rescueplan::heuristics
