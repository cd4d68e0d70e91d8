#include "heuristics/memetic/memetic_options.h"

#include <cmath>

#include <fmt/format.h>

namespace rescueplan::heuristics::memetic {

std::string MemeticOptions::invalid_reason() const {
  if (!(tie_weight >= 0.0) || !std::isfinite(tie_weight)) return "tie_weight must be finite and >= 0";
  if (!(time_limit_s >= 0.0) || !std::isfinite(time_limit_s)) return "time_limit_s must be finite and >= 0 (0: none)";
  if (max_iterations < 0) return "max_iterations must be >= 0 (0: none)";
  if (max_iterations_no_improvement < 0) return "max_iterations_no_improvement must be >= 0 (0: none)";
  if (time_limit_s == 0.0 && max_iterations == 0 && max_iterations_no_improvement == 0)
    return "no stop condition: set time_limit_s, max_iterations or max_iterations_no_improvement";
  if (min_population < 2) return fmt::format("min_population must be >= 2, got {}", min_population);
  if (generation_size < 1) return fmt::format("generation_size must be >= 1, got {}", generation_size);
  if (initial_individuals < 1) return fmt::format("initial_individuals must be >= 1, got {}", initial_individuals);
  if (initial_batch < 1) return fmt::format("initial_batch must be >= 1, got {}", initial_batch);
  if (elite < 0 || elite > min_population) return fmt::format("elite must be in [0, min_population], got {}", elite);
  if (close < 1) return fmt::format("close must be >= 1, got {}", close);
  if (restart_after < 0) return "restart_after must be >= 0 (0: never)";
  if (granular_neighbours < 1) return fmt::format("granular_neighbours must be >= 1, got {}", granular_neighbours);
  if (held_karp_max_tasks < 0 || held_karp_max_tasks > 16)
    return fmt::format("held_karp_max_tasks must be in [0, 16], got {}", held_karp_max_tasks);
  if (!(target_feasible > 0.0 && target_feasible < 1.0)) return "target_feasible must be in (0, 1)";
  if (penalty_update_interval < 1) return "penalty_update_interval must be >= 1";
  if (!(repair_probability >= 0.0 && repair_probability <= 1.0)) return "repair_probability must be in [0, 1]";
  if (islands < 1 || islands > 64) return fmt::format("islands must be in [1, 64], got {}", islands);
  if (migration_interval < 1) return fmt::format("migration_interval must be >= 1, got {}", migration_interval);
  if (offspring_batch < 1 || offspring_batch > 64)
    return fmt::format("offspring_batch must be in [1, 64], got {}", offspring_batch);
  if (threads < 0 || threads > 64) return fmt::format("threads must be in [0, 64] (0: automatic), got {}", threads);
  return "";
}

void MemeticOptions::record(MethodRecord& method, const std::string& prefix) const {
  set_method(method, "objective", std::string(to_string(objective)));
  if (seed >= 0) set_method(method, "seed", seed);
  set_method(method, prefix + "tie_weight", tie_weight);
  set_method(method, prefix + "time_limit_s", time_limit_s);
  set_method(method, prefix + "max_iterations", max_iterations);
  set_method(method, prefix + "max_iterations_no_improvement", max_iterations_no_improvement);
  set_method(method, prefix + "min_population", std::int64_t{min_population});
  set_method(method, prefix + "generation_size", std::int64_t{generation_size});
  set_method(method, prefix + "initial_individuals", std::int64_t{initial_individuals});
  set_method(method, prefix + "initial_batch", std::int64_t{initial_batch});
  set_method(method, prefix + "elite", std::int64_t{elite});
  set_method(method, prefix + "close", std::int64_t{close});
  set_method(method, prefix + "restart_after", restart_after);
  set_method(method, prefix + "granular_neighbours", std::int64_t{granular_neighbours});
  set_method(method, prefix + "held_karp_max_tasks", std::int64_t{held_karp_max_tasks});
  set_method(method, prefix + "swap_star", swap_star);
  set_method(method, prefix + "target_feasible", target_feasible);
  set_method(method, prefix + "penalty_update_interval", std::int64_t{penalty_update_interval});
  set_method(method, prefix + "repair_probability", repair_probability);
  set_method(method, prefix + "islands", std::int64_t{islands});
  set_method(method, prefix + "migration_interval", migration_interval);
  set_method(method, prefix + "offspring_batch", std::int64_t{offspring_batch});
}

MemeticOptions start_plan_options(MemeticOptions base, double budget_s) {
  base.objective = Objective::distance;
  base.max_iterations = 2000;
  base.max_iterations_no_improvement = 500;
  base.time_limit_s = 0.1 * budget_s;
  return base;
}

}  // namespace rescueplan::heuristics::memetic
