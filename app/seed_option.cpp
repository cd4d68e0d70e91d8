#include "app/seed_option.h"

#include <charconv>

namespace rescueplan::app {

std::optional<std::uint64_t> parse_seed(const std::string& text) {
  if (text.empty()) return std::nullopt;
  for (char c : text)
    if (c < '0' || c > '9') return std::nullopt;  // no sign, exponent, point or space
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;  // above 2^64 - 1
  return value;
}

CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& description) {
  const CLI::Validator seed_range(
      [](std::string& text) -> std::string {
        return parse_seed(text) ? std::string() : "expected an integer from 0 to 18446744073709551615, got " + text;
      },
      "0..2^64-1", "seed");
  return command
      .add_option_function<std::string>(
          "--seed", [&seed](const std::string& text) { seed = *parse_seed(text); }, description)
      ->check(seed_range)
      ->default_str(std::to_string(seed));
}

}  // namespace rescueplan::app
