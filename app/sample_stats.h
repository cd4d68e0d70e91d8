#pragma once
// The mean and sample standard deviation the bench tables print (NaN for an empty sample, sd 0 for one).

#include <cmath>
#include <numeric>
#include <vector>

namespace rescueplan::app {

struct SampleStats {
  double mean = NAN, sd = NAN;
  int n = 0;
};

inline SampleStats sample_stats(const std::vector<double>& v) {
  SampleStats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

}  // namespace rescueplan::app
