#pragma once
// The mean and sample standard deviation the bench tables print (NaN for an empty sample, sd 0 for one).

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace rescueplan::app {

struct SampleStats {
  double mean = NAN, sd = NAN;
  int n = 0;
  int infeasible = 0;  // runs left out of the sample (method_stats)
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

// Over the runs of one setting and method (a Run has `setting`, `method` and `feasible`): the statistics of
// `field` on the feasible runs where it is a number; the others counted as infeasible.
template <class Run>
SampleStats method_stats(const std::vector<Run>& runs, const std::string& setting, const std::string& method,
                         double Run::*field) {
  std::vector<double> v;
  int left_out = 0;
  for (const Run& r : runs)
    if (r.setting == setting && r.method == method) {
      if (r.feasible && std::isfinite(r.*field))
        v.push_back(r.*field);
      else
        ++left_out;
    }
  SampleStats s = sample_stats(v);
  s.infeasible = left_out;
  return s;
}

}  // namespace rescueplan::app
