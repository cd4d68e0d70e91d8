#pragma once
// Internal to the lower bounds: the Hungarian method (shortest augmenting paths with potentials) on a
// rows x cols cost matrix, rows <= cols, every row assigned to a distinct column. The bounds use only its
// column potentials, as Lagrangian multipliers of the column constraints: a dual built from any potentials
// is valid, whatever rounding the method made, so no bound depends on it being exact.

#include <cstddef>
#include <vector>

namespace rescueplan::exact::detail {

// The column potentials v (one per column) at the end of the method; it keeps u_r + v_c <= cost_rc.
// `cost` is row-major and finite.
std::vector<double> hungarian_column_potentials(const std::vector<double>& cost, std::size_t rows, std::size_t cols);

}  // namespace rescueplan::exact::detail
