#pragma once
// The --seed option of every command that draws random numbers: exactly the integers 0 .. 2^64 - 1, written
// in decimal digits. CLI11's own integer conversion takes "-1" (wrapping it to 2^64 - 1) and "1e23"
// (saturating it), which would make different arguments the same seed.

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace rescueplan::app {

// The seed written in `text`, or nothing when it is not a decimal integer in 0 .. 2^64 - 1.
std::optional<std::uint64_t> parse_seed(const std::string& text);

CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& description = "random seed");

}  // namespace rescueplan::app
