#include "heuristics/genetic_options.h"

#include <cmath>

#include <fmt/format.h>

namespace rescueplan::heuristics {

std::string StopCondition::invalid_reason() const {
  if (max_generations < 0) return fmt::format("max_generations must be >= 0, got {}", max_generations);
  if (!(time_limit_s >= 0.0) || !std::isfinite(time_limit_s)) return "time_limit_s must be finite and >= 0 (0: none)";
  if (stall_generations < 0) return "stall_generations must be >= 0 (0: none)";
  return "";
}

void StopCondition::record(MethodRecord& method, const std::string& prefix) const {
  set_method(method, prefix + "max_generations", std::int64_t{max_generations});
  set_method(method, prefix + "time_limit_s", time_limit_s);
  set_method(method, prefix + "stall_generations", std::int64_t{stall_generations});
}

std::string GaOptions::invalid_reason() const {
  if (population < 2) return fmt::format("population must be >= 2, got {}", population);
  if (tournament_size < 1) return fmt::format("tournament_size must be >= 1, got {}", tournament_size);
  if (!(crossover_rate >= 0.0 && crossover_rate <= 1.0)) return "crossover_rate must be in [0, 1]";
  if (!(mutation_rate >= 0.0 && mutation_rate <= 1.0)) return "mutation_rate must be in [0, 1]";
  if (std::string why = penalties.invalid_reason(); !why.empty()) return why;
  return stop.invalid_reason();
}

void GaOptions::record(MethodRecord& method, const std::string& prefix) const {
  set_method(method, "objective", std::string(to_string(objective)));
  if (seed >= 0) set_method(method, "seed", seed);
  set_method(method, prefix + "population", std::int64_t{population});
  set_method(method, prefix + "tournament_size", std::int64_t{tournament_size});
  set_method(method, prefix + "crossover_rate", crossover_rate);
  set_method(method, prefix + "mutation_rate", mutation_rate);
  set_method(method, prefix + "repair", repair);
  penalties.record(method, prefix);
  stop.record(method, prefix);
}

std::string EgaOptions::invalid_reason() const {
  if (std::string why = ga.invalid_reason(); !why.empty()) return why;
  if (!(alpha >= 0.0) || !std::isfinite(alpha)) return "alpha must be finite and >= 0";
  if (!(elite_percent >= 0.0 && elite_percent < 100.0)) return "elite_percent must be in [0, 100)";
  return "";
}

void EgaOptions::record(MethodRecord& method, const std::string& prefix) const {
  ga.record(method, prefix);
  set_method(method, prefix + "alpha", alpha);
  set_method(method, prefix + "elite_percent", elite_percent);
}

}  // namespace rescueplan::heuristics
