#pragma once
// CVRPLIB (.vrp) and TSPLIB (.tsp) readers: each file becomes an Instance without obstacles whose distances
// are fixed by the file's convention (FixedDistances), node 1 (or the DEPOT_SECTION's node) the base.

#include <filesystem>
#include <string>
#include <vector>

#include "formulation/instance.h"

namespace rescueplan {

// How EUC_2D coordinates become distances: real Euclidean, or rounded to the nearest integer (TSPLIB's
// nint, which CVRPLIB optima assume). GEO and EXPLICIT files always use their own convention.
enum class EuclideanRule { real, rounded };

struct BenchmarkOptions {
  int vehicles = 0;  // 0: the file's own count ("-k5" in the name, "No of trucks" in the comment), else 1
  EuclideanRule euclidean = EuclideanRule::rounded;
};

// Task ids are the file's node numbers as strings ("2", "3", ...), so solutions read back unchanged.
// One vehicle type "vehicle" (ground kind, no obstacles), speed 1, unlimited range, payload the file's
// CAPACITY (unlimited for TSP files). Positions are the file's coordinates, or the display coordinates,
// or (for EXPLICIT files without either) points on a unit circle, used only for pictures.
Instance read_benchmark(const std::filesystem::path& path, const BenchmarkOptions& options);

// True when the path names a benchmark file rather than a JSON scenario (.vrp or .tsp).
bool is_benchmark_file(const std::filesystem::path& path);

// Known solutions: a CVRPLIB .sol (customers numbered from 1, i.e. node c + 1) or a TSPLIB .tour; each route
// is the task ids in visiting order, base excluded.
std::vector<std::vector<std::string>> read_benchmark_solution(const std::filesystem::path& path);

}  // namespace rescueplan
