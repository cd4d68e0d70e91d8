#include "formulation/sortie_cut_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/tolerance.h"

namespace rescueplan {

void SortieCutSearch::reset(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                            Objective objective) {
  instance_ = &instance;
  type_ = &type;
  m_ = &m;
  latency_ = objective == Objective::latency;
  releases_ = instance.has_release_times();
  objective_ = objective;
  max_sorties_ = static_cast<std::size_t>(std::max(type.sorties, 1));
  tasks_.clear();
  sorties_.clear();
  row_begin_.assign(1, 0);
  for (auto& f : fronts_) f.clear();
  store_.assign(1, Label{});
  store_size_.assign(1, 1);
  if (fronts_.size() < max_sorties_ + 1) fronts_.resize(max_sorties_ + 1);
  front(0, 0).push_back(0);
}

void SortieCutSearch::truncate(std::size_t length) {
  if (length >= tasks_.size()) return;
  if (max_sorties_ > 1) {
    for (std::size_t served = length + 1; served <= tasks_.size(); ++served)
      for (std::size_t k = 0; k <= max_sorties_; ++k) front(k, served).clear();
    store_.resize(store_size_[length]);
    store_size_.resize(length + 1);
    sorties_.resize(row_begin_[length]);
    row_begin_.resize(length + 1);
  }
  tasks_.resize(length);
}

void SortieCutSearch::assign(std::span<const std::size_t> tasks) {
  const std::size_t common =
      static_cast<std::size_t>(std::mismatch(tasks_.begin(), tasks_.end(), tasks.begin(), tasks.end()).first - tasks_.begin());
  truncate(common);
  for (std::size_t k = common; k < tasks.size(); ++k) push_back(tasks[k]);
}

void SortieCutSearch::insert_pareto(std::vector<std::size_t>& front, const Label& candidate) {
  const auto dominates = [](const Label& a, const Label& b) { return a.finish_s <= b.finish_s && a.secondary <= b.secondary; };
  for (std::size_t i : front)
    if (dominates(store_[i], candidate)) return;
  std::erase_if(front, [&](std::size_t i) { return dominates(candidate, store_[i]); });
  store_.push_back(candidate);
  front.push_back(store_.size() - 1);
}

bool SortieCutSearch::time_sortie(std::size_t first, std::size_t last, double start, double& finish,
                                  double& latency) const {
  double clock = start;
  latency = 0.0;
  std::size_t at = 0;
  for (std::size_t k = first; k <= last; ++k) {
    const Task& task = instance_->tasks()[tasks_[k]];
    clock += (*m_)(at, tasks_[k] + 1) / type_->speed_mps;
    clock = std::max(clock, task.release_s);
    if (!within_limit(clock, task.deadline_s)) return false;
    latency += task.priority * clock;
    clock += task.service_time_s;
    at = tasks_[k] + 1;
  }
  finish = clock + (*m_)(at, 0) / type_->speed_mps;
  return true;
}

void SortieCutSearch::push_back(std::size_t task_index) {
  const std::size_t j = tasks_.size();
  tasks_.push_back(task_index);
  if (max_sorties_ == 1) return;  // timed as it is (best)
  const VehicleType& type = *type_;
  const DistanceMatrix& m = *m_;
  const Task& task = instance_->tasks()[task_index];
  const std::size_t node = task_index + 1;
  if (fronts_.size() < (j + 2) * (max_sorties_ + 1)) fronts_.resize((j + 2) * (max_sorties_ + 1));

  // Row j: every sortie that ends with this task, extended from those that ended with the task before.
  // The leg into the task is the same for all of them but the one it starts (from the base), so each
  // quotient is computed once; it is the same quotient best_sortie_cut took per sortie.
  const double back = m(node, 0), back_s = back / type.speed_mps;
  const double leg_on = j > 0 ? m(tasks_[j - 1] + 1, node) : 0.0, leg_on_s = leg_on / type.speed_mps;
  const double leg_out = m(0, node), leg_out_s = leg_out / type.speed_mps;
  const std::size_t previous_begin = j > 0 ? row_begin_[j - 1] : 0, row = row_begin_[j];
  for (std::size_t q = previous_begin; q <= row; ++q) {
    Sortie s;
    const bool first = q == row;  // the sortie that starts here
    if (first) {
      s.latest_start = std::numeric_limits<double>::infinity();
      s.start = j;
    } else {
      s = sorties_[q];  // by value and by index: the push_back below may move the row before
    }
    s.open_length += first ? leg_out : leg_on;
    s.travel_s += first ? leg_out_s : leg_on_s;
    s.load += task.demand_kg;
    // Beyond the payload, or already beyond the range before the way back: no longer sortie is possible.
    if (!within_limit(s.load, type.payload_kg) || !within_limit(s.open_length, type.range_m)) continue;
    const double offset = s.travel_s;  // arrival after the sortie's start
    s.weight += task.priority;
    s.relative_latency += task.priority * offset;
    if (task.has_deadline()) s.latest_start = std::min(s.latest_start, task.deadline_s - offset);
    s.travel_s += task.service_time_s;
    s.length = s.open_length + back;
    s.in_range = within_limit(s.length, type.range_m);
    if (s.in_range) s.duration = s.travel_s + back_s;
    sorties_.push_back(s);
  }
  const std::size_t row_end = sorties_.size();
  row_begin_.push_back(row_end);

  // The labels serving j + 1 tasks: a last sortie over tasks [i, j] after a label serving i tasks, in the
  // order best_sortie_cut tried them (fewer tasks served before first, each front in its order).
  for (std::size_t k = 0; k < max_sorties_; ++k) {
    std::vector<std::size_t>& target = front(k + 1, j + 1);
    for (std::size_t q = row; q < row_end; ++q) {
      const Sortie& s = sorties_[q];
      if (!s.in_range) continue;
      const std::vector<std::size_t>& from = front(k, s.start);
      // A front is never one being extended here (k + 1 > k), so it may be read in place; the parent label
      // is copied because insert_pareto may grow the store and move it.
      for (std::size_t li : from) {
        const Label parent = store_[li];
        const double start = k == 0 ? type.ready_s : parent.finish_s + type.turnaround_s;
        // The same comparison schedule_sorties makes, task by task, decides lateness: recheck exactly
        // when the slack test is close.
        if (start > s.latest_start + 1e-9 * std::max(1.0, std::abs(s.latest_start))) continue;
        Label next;
        next.distance_m = parent.distance_m + s.length;
        if (releases_) {
          // A later start still never helps (waiting for a release only absorbs slack), so the labels'
          // dominance holds; only the arithmetic of a sortie's times changes.
          double latency = 0.0;
          if (!time_sortie(s.start, j, start, next.finish_s, latency)) continue;
          next.secondary = latency_ ? parent.secondary + latency : next.distance_m;
        } else {
          next.finish_s = start + s.duration;
          next.secondary = latency_ ? parent.secondary + s.weight * start + s.relative_latency : next.distance_m;
        }
        next.served = j + 1;
        next.parent = li;
        insert_pareto(target, next);
      }
    }
  }
  store_size_.push_back(store_.size());
}

bool SortieCutSearch::best(SortieSchedule& out) {
  const std::size_t n = tasks_.size();
  if (max_sorties_ == 1 || n == 0) {
    schedule_sorties(*instance_, *type_, *m_, tasks_, {}, out);
    return keeps_limits(*type_, out);
  }
  bool found = false;
  for (std::size_t k = 1; k <= max_sorties_; ++k)
    for (std::size_t li : front(k, n)) {
      sizes_.clear();
      for (std::size_t at = li; at != 0; at = store_[at].parent)
        sizes_.push_back(store_[at].served - store_[store_[at].parent].served);
      std::reverse(sizes_.begin(), sizes_.end());
      schedule_sorties(*instance_, *type_, *m_, tasks_, sizes_, candidate_);
      // The labels' slack test and the schedule's per-task test agree but for rounding; the schedule decides.
      if (!keeps_limits(*type_, candidate_)) continue;
      if (!found || route_rank(candidate_, objective_) < route_rank(out, objective_)) {
        std::swap(out, candidate_);
        found = true;
      }
    }
  return found;
}

}  // namespace rescueplan
