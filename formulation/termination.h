#pragma once
// When a solver stops, one condition shared by every method (after OMPL's PlannerTerminationCondition): a
// wall-clock deadline (steady clock), an iteration budget, "no improvement for K iterations", and their
// combinations with || (the first that holds) and && (all hold). The method owns the counters (Progress)
// and asks `reason(progress)` where it may stop; only a deadline reads the clock, so a run stopped by a
// budget or a stall is identical on every machine.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace rescueplan {

// What the method has done so far, in its own unit (generations, offspring, evaluations, nodes).
struct Progress {
  std::int64_t iterations = 0;
  std::int64_t since_improvement = 0;  // iterations since the best solution last improved
};

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  Termination() = default;  // never stops

  // Reasons are the names the method records as its "stop_reason".
  static Termination deadline(Clock::time_point at, std::string reason = "time_limit");
  // A deadline `seconds` after `from`; seconds <= 0 means no deadline (never stops).
  static Termination after_seconds(double seconds, Clock::time_point from = Clock::now(),
                                   std::string reason = "time_limit");
  // Stops once progress.iterations >= n (n <= 0: at once; a method whose 0 means "no budget" passes
  // Termination{} instead).
  static Termination after_iterations(std::int64_t n, std::string reason = "max_iterations");
  // Stops once progress.since_improvement >= k; k <= 0 means none.
  static Termination after_no_improvement(std::int64_t k, std::string reason = "no_improvement");

  friend Termination operator||(const Termination& a, const Termination& b);
  friend Termination operator&&(const Termination& a, const Termination& b);

  // The reason of the condition that holds (for ||, the first from the left; for &&, the right-most), or
  // nullopt when the method should go on.
  std::optional<std::string> reason(const Progress& progress) const;
  bool operator()(const Progress& progress) const { return reason(progress).has_value(); }

  // True when no condition can ever hold.
  bool never() const { return node_ == nullptr; }
  // The earliest deadline that alone stops the run (through || only), for solvers that take a number of
  // seconds (CBC); nullopt when none.
  std::optional<Clock::time_point> earliest_deadline() const;
  // Seconds from now to earliest_deadline() (<= 0 when passed), nullopt when none.
  std::optional<double> seconds_left() const;

  struct Node;  // the condition tree, defined in termination.cpp

 private:
  explicit Termination(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  std::shared_ptr<const Node> node_;  // null: never
};

}  // namespace rescueplan
