#include "formulation/exact/route_master.h"

#include <algorithm>

namespace rescueplan::exact::detail {

RouteMaster::RouteMaster(std::size_t tasks, const std::vector<double>& max_routes, double artificial_cost)
    : n_(tasks), slots_(max_routes.size()), columns_(static_cast<int>(tasks)) {
  lp_.setLogLevel(0);
  std::vector<double> row_lo(tasks, 1.0), row_hi(tasks, 1.0);
  for (double u : max_routes) {
    row_lo.push_back(-COIN_DBL_MAX);
    row_hi.push_back(u);
  }
  std::vector<CoinBigIndex> start(tasks + 1);
  std::vector<int> index(tasks);
  std::vector<double> value(tasks, 1.0), lo(tasks, 0.0), hi(tasks, COIN_DBL_MAX), cost(tasks, artificial_cost);
  for (std::size_t i = 0; i <= tasks; ++i) start[i] = static_cast<CoinBigIndex>(i);
  for (std::size_t i = 0; i < tasks; ++i) index[i] = static_cast<int>(i);
  lp_.loadProblem(static_cast<int>(tasks), static_cast<int>(row_lo.size()), start.data(), index.data(), value.data(),
                  lo.data(), hi.data(), cost.data(), row_lo.data(), row_hi.data());
}

int RouteMaster::add(std::size_t slot, const RouteColumn& column, const std::vector<std::pair<int, double>>& cut_entries) {
  std::vector<std::pair<int, double>> entries;
  for (std::size_t t : column.tasks) entries.emplace_back(static_cast<int>(t), 1.0);
  entries.emplace_back(static_cast<int>(n_ + slot), 1.0);
  for (const auto& [cut, value] : cut_entries)
    if (value != 0.0) entries.emplace_back(static_cast<int>(n_ + slots_) + cut, value);
  std::sort(entries.begin(), entries.end());
  for (std::size_t e = 0; e < entries.size(); ++e)
    if (e > 0 && entries[e].first == entries[e - 1].first) {
      values_.back() += entries[e].second;  // an ng-route visiting a task twice covers its row twice
    } else {
      rows_.push_back(entries[e].first);
      values_.push_back(entries[e].second);
    }
  pending_costs_.push_back(column.cost);
  starts_.push_back(static_cast<CoinBigIndex>(rows_.size()));
  return num_columns() - 1;
}

int RouteMaster::add_cut(const std::vector<std::pair<int, double>>& entries, double rhs) {
  flush();
  std::vector<int> columns;
  std::vector<double> values;
  for (const auto& [column, value] : entries) {
    columns.push_back(column);
    values.push_back(value);
  }
  const CoinBigIndex start[2] = {0, static_cast<CoinBigIndex>(columns.size())};
  const double lo = rhs, hi = COIN_DBL_MAX;
  lp_.addRows(1, &lo, &hi, start, columns.data(), values.data());
  return static_cast<int>(cuts_++);
}

void RouteMaster::set_column_upper(int column, double upper) {
  flush();
  lp_.setColumnUpper(column, upper);
}

void RouteMaster::set_route_bounds(std::size_t slot, double lower, double upper) {
  lp_.setRowLower(static_cast<int>(n_ + slot), lower > 0.0 ? lower : -COIN_DBL_MAX);
  lp_.setRowUpper(static_cast<int>(n_ + slot), upper);
}

void RouteMaster::flush() {
  if (!pending_costs_.empty()) {
    const std::vector<double> lo(pending_costs_.size(), 0.0), hi(pending_costs_.size(), COIN_DBL_MAX);
    lp_.addColumns(static_cast<int>(pending_costs_.size()), lo.data(), hi.data(), pending_costs_.data(), starts_.data(),
                   rows_.data(), values_.data());
    columns_ += static_cast<int>(pending_costs_.size());
    pending_costs_.clear();
    rows_.clear();
    values_.clear();
    starts_.assign(1, 0);
  }
}

bool RouteMaster::solve() {
  flush();
  lp_.primal();
  if (lp_.isProvenOptimal()) return true;
  lp_.allSlackBasis(true);
  lp_.primal();
  return lp_.isProvenOptimal();
}

std::vector<double> RouteMaster::task_duals() const {
  const double* y = lp_.dualRowSolution();
  return {y, y + n_};
}

std::vector<double> RouteMaster::cut_duals() const {
  const double* y = lp_.dualRowSolution() + n_ + slots_;
  std::vector<double> duals(y, y + cuts_);
  for (double& d : duals) d = std::max(0.0, d);
  return duals;
}

double RouteMaster::artificial_use() const {
  const double* x = lp_.primalColumnSolution();
  return n_ == 0 ? 0.0 : *std::max_element(x, x + n_);
}

}  // namespace rescueplan::exact::detail
