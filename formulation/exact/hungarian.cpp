#include "formulation/exact/hungarian.h"

#include <limits>

namespace rescueplan::exact::detail {

std::vector<double> hungarian_column_potentials(const std::vector<double>& cost, std::size_t rows, std::size_t cols) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // 1-based internally: column 0 is the artificial start of each augmenting path.
  std::vector<double> u(rows + 1, 0.0), v(cols + 1, 0.0);
  std::vector<std::size_t> match(cols + 1, 0), way(cols + 1, 0);
  for (std::size_t row = 1; row <= rows; ++row) {
    match[0] = row;
    std::size_t col0 = 0;
    std::vector<double> minv(cols + 1, inf);
    std::vector<char> used(cols + 1, 0);
    do {
      used[col0] = 1;
      const std::size_t r = match[col0];
      double delta = inf;
      std::size_t col1 = 0;
      for (std::size_t col = 1; col <= cols; ++col)
        if (!used[col]) {
          const double cur = cost[(r - 1) * cols + (col - 1)] - u[r] - v[col];
          if (cur < minv[col]) {
            minv[col] = cur;
            way[col] = col0;
          }
          if (minv[col] < delta) {
            delta = minv[col];
            col1 = col;
          }
        }
      for (std::size_t col = 0; col <= cols; ++col)
        if (used[col]) {
          u[match[col]] += delta;
          v[col] -= delta;
        } else {
          minv[col] -= delta;
        }
      col0 = col1;
    } while (match[col0] != 0);
    do {
      const std::size_t col1 = way[col0];
      match[col0] = match[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  return std::vector<double>(v.begin() + 1, v.end());
}

}  // namespace rescueplan::exact::detail
