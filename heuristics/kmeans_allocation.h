#pragma once
// The paper's "K-Means clustering" baseline: cluster the task positions, one cluster per vehicle, then match
// clusters to vehicles respecting payload and range (docs/heuristics.md, "K-Means").

#include <cstdint>
#include <string>

#include "core/random.h"
#include "formulation/assignment.h"

namespace rescueplan::heuristics {

struct KMeansOptions {
  int max_iterations = 100;  // Lloyd iterations
  bool repair = true;        // move tasks off clusters that break payload or range (repair_routes)
  std::int64_t seed = -1;    // recorded only (the Rng passed in must come from it); -1: not recorded

  std::string invalid_reason() const;
  void record(MethodRecord& method) const;
};

// k = min(#vehicles, #tasks) clusters by k-means++ over the task positions. Clusters in decreasing total
// demand each go to the unused vehicle that can serve the whole cluster (payload, and range of the cluster's
// nearest-neighbour route from the base by its kind's distances) with the smallest payload, then the
// shortest route; when none can, to the unused vehicle with the largest payload (then range). Each route is
// visited in nearest-neighbour order. Then the repair pass; infeasible with a reason when it does not
// succeed. Method record: "allocation": "kmeans" and "kmeans.*".
SolveResult allocate_kmeans(const Instance& instance, const TravelMatrices& travel, const KMeansOptions& options, Rng& rng);

}  // namespace rescueplan::heuristics
