#pragma once
// Internal to column generation and branch-and-price: the set-partitioning master on CLP. Rows 0..n-1 cover
// each task exactly once; rows n..n+K-1 bound the routes of type slot k; rows after them are cuts (>=)
// added by branch-and-price. Columns 0..n-1 are artificial (task i alone, at `artificial_cost`), so that
// every restricted master is feasible. The ClpSimplex object lives across rounds and nodes: columns and
// rows are appended, bounds changed, and the primal simplex restarts from the previous basis.

#include <coin/ClpSimplex.hpp>

#include <cstddef>
#include <utility>
#include <vector>

#include "formulation/exact/labelling_pricer.h"

namespace rescueplan::exact::detail {

class RouteMaster {
 public:
  RouteMaster(std::size_t tasks, const std::vector<double>& max_routes, double artificial_cost);

  // Buffered until the next solve. `cut_entries` are (cut number, coefficient) of the column in cut rows
  // that already exist. Returns the column's index (artificial columns first).
  int add(std::size_t slot, const RouteColumn& column, const std::vector<std::pair<int, double>>& cut_entries = {});
  // A cut sum_j coefficient_j x_j >= rhs over existing columns (index, coefficient); its number is returned.
  int add_cut(const std::vector<std::pair<int, double>>& entries, double rhs);
  void set_column_upper(int column, double upper);
  void set_route_bounds(std::size_t slot, double lower, double upper);

  // Primal simplex from the last basis; from scratch if that fails.
  bool solve();
  // After a failed solve: CLP proved the LP infeasible (only route-count bounds can do that, the artificial
  // columns cover every task).
  bool proven_infeasible() const { return lp_.isProvenPrimalInfeasible(); }

  std::size_t num_tasks() const { return n_; }
  int num_columns() const { return columns_ + static_cast<int>(pending_costs_.size()); }
  std::size_t num_cuts() const { return cuts_; }
  double value() const { return lp_.objectiveValue(); }
  std::vector<double> task_duals() const;
  // The dual of a route-count row as CLP gives it: <= 0 while only its upper bound binds.
  double count_dual(std::size_t slot) const { return lp_.dualRowSolution()[n_ + slot]; }
  // Cut duals, clamped at 0 (a >= row of a minimisation).
  std::vector<double> cut_duals() const;
  const double* primal() const { return lp_.primalColumnSolution(); }
  // The largest value of an artificial column in the last solution.
  double artificial_use() const;

 private:
  void flush();  // the buffered columns into the LP

  std::size_t n_ = 0, slots_ = 0, cuts_ = 0;
  int columns_ = 0;  // in the LP
  ClpSimplex lp_;
  std::vector<CoinBigIndex> starts_{0};
  std::vector<int> rows_;
  std::vector<double> values_, pending_costs_;
};

}  // namespace rescueplan::exact::detail
