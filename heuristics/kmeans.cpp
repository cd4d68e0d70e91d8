#include "heuristics/kmeans.h"

#include <algorithm>
#include <stdexcept>

namespace rescueplan::heuristics {
namespace {

double squared_distance(Point a, Point b) { return dot(a - b, a - b); }

std::size_t nearest(const std::vector<Point>& centers, Point p) {
  std::size_t best = 0;
  for (std::size_t c = 1; c < centers.size(); ++c)
    if (squared_distance(centers[c], p) < squared_distance(centers[best], p)) best = c;
  return best;
}

}  // namespace

Clustering kmeans_plus_plus(std::span<const Point> points, std::size_t k, int max_iterations, Rng& rng) {
  Clustering out;
  if (points.empty()) return out;
  if (k == 0) throw std::invalid_argument("k-means: k must be >= 1");
  k = std::min(k, points.size());

  // k-means++ seeding.
  out.centers.push_back(points[rng.below(static_cast<std::uint64_t>(points.size()))]);
  std::vector<double> d2(points.size());
  while (out.centers.size() < k) {
    double total = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      d2[i] = squared_distance(points[i], out.centers[nearest(out.centers, points[i])]);
      total += d2[i];
    }
    std::size_t pick = 0;
    if (total > 0.0) {
      double r = rng.uniform() * total;
      for (pick = 0; pick + 1 < points.size() && (r -= d2[pick]) >= 0.0; ++pick) {}
      if (d2[pick] == 0.0)  // round-off ran past the end: the last point not yet chosen
        for (std::size_t i = points.size(); i-- > 0;)
          if (d2[i] > 0.0) {
            pick = i;
            break;
          }
    } else {
      pick = rng.below(static_cast<std::uint64_t>(points.size()));  // all points coincide with centres
    }
    out.centers.push_back(points[pick]);
  }

  // Lloyd iterations.
  out.label.assign(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) out.label[i] = nearest(out.centers, points[i]);
  for (out.iterations = 0; out.iterations < max_iterations;) {
    ++out.iterations;
    std::vector<Point> sum(k);
    std::vector<std::size_t> count(k, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      sum[out.label[i]] = sum[out.label[i]] + points[i];
      ++count[out.label[i]];
    }
    for (std::size_t c = 0; c < k; ++c) {
      if (count[c] > 0) {
        out.centers[c] = (1.0 / static_cast<double>(count[c])) * sum[c];
        continue;
      }
      // An empty cluster takes the point farthest from its own centre.
      std::size_t far = 0;
      for (std::size_t i = 1; i < points.size(); ++i)
        if (squared_distance(points[i], out.centers[out.label[i]]) > squared_distance(points[far], out.centers[out.label[far]]))
          far = i;
      out.centers[c] = points[far];
    }
    bool changed = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::size_t c = nearest(out.centers, points[i]);
      changed = changed || c != out.label[i];
      out.label[i] = c;
    }
    if (!changed) break;
  }
  return out;
}

}  // namespace rescueplan::heuristics
