#include "validation/violation_code.h"

#include <array>
#include <utility>

namespace rescueplan::validation {
namespace {

constexpr std::array<std::pair<ViolationCode, std::string_view>, 23> kNames{{
    {ViolationCode::task_missing, "task-missing"},
    {ViolationCode::task_duplicated, "task-duplicated"},
    {ViolationCode::task_unknown, "task-unknown"},
    {ViolationCode::vehicle_unknown, "vehicle-unknown"},
    {ViolationCode::vehicle_reused, "vehicle-reused"},
    {ViolationCode::payload_exceeded, "payload-exceeded"},
    {ViolationCode::range_exceeded, "range-exceeded"},
    {ViolationCode::path_not_at_base, "path-not-at-base"},
    {ViolationCode::task_not_on_path, "task-not-on-path"},
    {ViolationCode::out_of_bounds, "out-of-bounds"},
    {ViolationCode::clearance, "clearance"},
    {ViolationCode::curvature, "curvature"},
    {ViolationCode::summary_mismatch, "summary-mismatch"},
    {ViolationCode::times_invalid, "times-invalid"},
    {ViolationCode::deadline_missed, "deadline-missed"},
    {ViolationCode::sorties_exceeded, "sorties-exceeded"},
    {ViolationCode::sortie_not_closed, "sortie-not-closed"},
    {ViolationCode::sorties_invalid, "sorties-invalid"},
    {ViolationCode::arrivals_mismatch, "arrivals-mismatch"},
    {ViolationCode::task_before_release, "task-before-release"},
    {ViolationCode::supplies_not_aboard, "supplies-not-aboard"},
    {ViolationCode::moves_after_loss, "moves-after-loss"},
    {ViolationCode::separation, "separation"},
}};

}  // namespace

std::string_view to_string(ViolationCode code) {
  for (const auto& [c, name] : kNames)
    if (c == code) return name;
  return "unknown";
}

std::optional<ViolationCode> violation_code(std::string_view name) {
  for (const auto& [c, n] : kNames)
    if (n == name) return c;
  return std::nullopt;
}

}  // namespace rescueplan::validation
