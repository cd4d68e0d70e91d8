// DistanceMatrix: row-major, +infinity for unreachable pairs, a checked accessor.
#include "core/distance_matrix.h"

#include <gtest/gtest.h>

#include <stdexcept>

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

}  // namespace
}  // namespace rescueplan
