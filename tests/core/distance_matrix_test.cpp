// DistanceMatrix: row-major, +infinity for unreachable pairs, a checked accessor, a permuted copy.
#include "core/distance_matrix.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace rescueplan {
namespace {

TEST(DistanceMatrix, IsRowMajorAndMarksInfiniteEntriesUnreachable) {
  DistanceMatrix m(2);
  m(0, 1) = 3.0;
  m(1, 0) = DistanceMatrix::unreachable;
  ASSERT_EQ(m.values().size(), 4u);
  EXPECT_EQ(m.values()[1], 3.0);
  EXPECT_TRUE(m.reachable(0, 1));
  EXPECT_FALSE(m.reachable(1, 0));
  EXPECT_TRUE(m.reachable(1, 1));
  EXPECT_FALSE(is_reachable(m.values()[2]));
}

TEST(DistanceMatrix, CheckedAccessThrowsOutsideTheMatrix) {
  const DistanceMatrix m(3, 1.5);
  EXPECT_EQ(m.at(2, 2), 1.5);
  EXPECT_THROW(m.at(3, 0), std::out_of_range);
  EXPECT_THROW(m.at(0, 3), std::out_of_range);
  EXPECT_THROW(DistanceMatrix().at(0, 0), std::out_of_range);
}

// Entry (i, j) of the copy is the original's (order[i], order[j]); an asymmetric matrix shows the
// orientation, and a selection of points gives the smaller matrix between them.
TEST(DistanceMatrix, PermutedListsThePointsInTheGivenOrder) {
  DistanceMatrix m(3);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) m(i, j) = 10.0 * static_cast<double>(i) + static_cast<double>(j);
  const std::vector<std::size_t> order{2, 0, 1};
  const DistanceMatrix p = permuted(m, order);
  ASSERT_EQ(p.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(p(i, j), m(order[i], order[j])) << i << ", " << j;
  EXPECT_EQ(p(0, 1), 20.0);  // from point 2 to point 0
  const std::vector<std::size_t> two{1, 2};
  const DistanceMatrix q = permuted(m, two);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q(0, 1), 12.0);
  EXPECT_EQ(q(1, 0), 21.0);
}

}  // namespace
}  // namespace rescueplan
