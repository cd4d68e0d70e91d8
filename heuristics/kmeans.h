#pragma once
// Lloyd's k-means with k-means++ seeding (Arthur and Vassilvitskii 2007) over planar points.

#include <cstddef>
#include <span>
#include <vector>

#include "core/random.h"
#include "formulation/instance.h"

namespace rescueplan::heuristics {

struct Clustering {
  std::vector<std::size_t> label;  // cluster of each point, 0..k-1
  std::vector<Point> centers;
  int iterations = 0;  // Lloyd iterations run
};

// k = min(k, points); every cluster non-empty when the points are distinct. Seeding: the first centre
// uniformly, each next one with probability proportional to the squared distance to the nearest chosen
// centre. Lloyd iterations until no label changes or max_iterations; an emptied cluster takes the point
// farthest from its centre. Throws std::invalid_argument when k == 0 and there are points.
Clustering kmeans_plus_plus(std::span<const Point> points, std::size_t k, int max_iterations, Rng& rng);

}  // namespace rescueplan::heuristics
