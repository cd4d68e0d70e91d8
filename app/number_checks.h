#pragma once
// Option checks that say what is wrong in a sentence: CLI11's PositiveNumber answers "--memetic-iterations 0"
// with "Value 0 not in range 0.000000 to 1.79e308" (its range printed in full), which reads as if 0 were
// allowed.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <string>

namespace rescueplan::app {

namespace detail {
inline CLI::Validator number_check(bool (*ok)(double), const char* what, const char* name) {
  return CLI::Validator(
      [ok, what](std::string& input) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(input.c_str(), &end);
        if (input.empty() || end != input.c_str() + input.size() || !std::isfinite(v)) return "expected a finite number, got " + input;
        return ok(v) ? std::string() : std::string("must be ") + what + ", got " + input;
      },
      name);
}
}  // namespace detail

// A number above zero (counts, limits, steps).
inline const CLI::Validator positive_number = detail::number_check([](double v) { return v > 0.0; }, "above 0", "POSITIVE");
// Zero or above (a time limit, where 0 means none).
inline const CLI::Validator non_negative_number =
    detail::number_check([](double v) { return v >= 0.0; }, "0 or above", "NON-NEGATIVE");

}  // namespace rescueplan::app
