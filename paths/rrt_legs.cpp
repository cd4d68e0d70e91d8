#include "paths/rrt_legs.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <span>
#include <tuple>
#include <utility>

#include "paths/informed_rrt_star.h"

namespace rescueplan::paths {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Depends only on (seed, kind, from, to), never on the order legs are asked for. OMPL ignores seed 0.
std::uint32_t leg_seed(std::uint64_t seed, VehicleKind kind, std::size_t from, std::size_t to) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ (kind == VehicleKind::air ? 1u : 2u));
  h = splitmix64(h ^ from);
  h = splitmix64(h ^ to);
  const auto s = static_cast<std::uint32_t>(h >> 32);
  return s == 0 ? 1u : s;
}

double gap_percent(double length, double geodesic) {
  if (!std::isfinite(length) || !std::isfinite(geodesic)) return kInfinity;
  if (geodesic <= 0.0) return 0.0;
  return 100.0 * (length - geodesic) / geodesic;
}

}  // namespace

std::string RrtOptions::invalid_reason() const {
  if (iterations == 0 && !(std::isfinite(time_budget_s) && time_budget_s > 0.0))
    return fmt::format("rrt.time_budget_s: must be a finite number > 0 when rrt.iterations is 0, got {}",
                       time_budget_s);
  if (!(std::isfinite(range_factor) && range_factor > 0.0))
    return fmt::format("rrt.range_factor: must be a finite number > 0, got {}", range_factor);
  if (!(goal_bias >= 0.0 && goal_bias <= 1.0))
    return fmt::format("rrt.goal_bias: must be in [0, 1], got {}", goal_bias);
  return "";
}

const char* to_string(LegStatus status) {
  switch (status) {
    case LegStatus::straight: return "straight";
    case LegStatus::solved: return "solved";
    case LegStatus::timeout: return "timeout";
    case LegStatus::infeasible: return "infeasible";
  }
  return "?";
}

std::string brief_report(const LegReport& r) {
  std::string line = fmt::format("{} {}->{} {}", rescueplan::to_string(r.kind), r.from, r.to, to_string(r.status));
  if (r.solved())
    line += fmt::format(": {:.1f} m, geodesic {:.1f} m ({:+.2f} %), {} waypoints", r.length_m, r.geodesic_length_m,
                        r.gap_percent, r.waypoints);
  if (r.leg_seed != 0) line += fmt::format(", {} iterations, seed {}", r.iterations, r.leg_seed);
  line += fmt::format(", {:.3f} s", r.planning_time_s);
  if (!r.reason.empty()) line += ": " + r.reason;
  return line;
}

UnsolvedLeg::UnsolvedLeg(LegReport report) : std::runtime_error(brief_report(report)), report_(std::move(report)) {}

geometry::Polyline remove_redundant_waypoints(const geometry::Polyline& path, const geometry::ObstacleField& field) {
  if (path.size() <= 2) return path;
  geometry::Polyline kept{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !field.is_clear(path[i], path[j])) --j;
    kept.push_back(path[j]);
    i = j;
  }
  return kept;
}

struct RrtLegs::Impl {
  Impl(const Instance& inst, const GeometryProfiles& given, RrtOptions opts)
      : instance(inst), options(std::move(opts)), profiles(given) {}
  // Owns its profiles.
  Impl(const Instance& inst, RrtOptions opts)
      : instance(inst), options(std::move(opts)), owned(std::make_unique<const GeometryProfiles>(inst)),
        profiles(*owned) {}

  RrtLeg plan(VehicleKind kind, std::size_t from, std::size_t to) const;

  const Instance& instance;
  const RrtOptions options;
  const std::unique_ptr<const GeometryProfiles> owned;
  const GeometryProfiles& profiles;

  mutable std::mutex cache_mutex;
  mutable std::map<std::tuple<int, std::size_t, std::size_t>, RrtLeg> cache;
};

RrtLeg RrtLegs::Impl::plan(VehicleKind kind, std::size_t from, std::size_t to) const {
  if (from > instance.num_tasks() || to > instance.num_tasks())
    throw std::out_of_range(fmt::format("rrt leg {}->{}: locations are 0..{}", from, to, instance.num_tasks()));
  const auto started = std::chrono::steady_clock::now();
  RrtLeg leg;
  LegReport& report = leg.report;
  report.from = from;
  report.to = to;
  report.kind = kind;
  report.length_m = report.rrt_length_m = kInfinity;
  const geometry::Point a = instance.location(from), b = instance.location(to);
  const auto finish = [&]() -> RrtLeg {
    report.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (report.solved()) {
      report.length_m = geometry::length(leg.path);
      report.waypoints = leg.path.size();
    } else {
      leg.path.clear();
    }
    report.gap_percent = gap_percent(report.length_m, report.geodesic_length_m);
    return std::move(leg);
  };

  if (instance.fixed_distances()) {
    leg.path = {a, b};
    report.status = LegStatus::straight;
    report.geodesic_length_m = report.rrt_length_m = geometry::distance(a, b);
    report.rrt_waypoints = 2;
    return finish();
  }

  const KindGeometry& profile = profiles.of(kind);
  const geometry::ObstacleField& field = profile.field();
  report.geodesic_length_m = profile.paths().distance(a, b).value_or(kInfinity);

  if (!field.is_clear(a) || !field.is_clear(b)) {
    report.status = LegStatus::infeasible;
    report.reason = fmt::format("location {} is inside an obstacle", field.is_clear(a) ? to : from);
    return finish();
  }
  if (field.is_clear(a, b)) {
    leg.path = {a, b};
    report.status = LegStatus::straight;
    report.rrt_length_m = geometry::distance(a, b);
    report.rrt_waypoints = 2;
    return finish();
  }
  if (!std::isfinite(report.geodesic_length_m)) {
    report.status = LegStatus::infeasible;
    report.reason = "the exact geodesic search finds no path (enclosed by obstacles)";
    return finish();
  }

  report.leg_seed = leg_seed(options.seed, kind, from, to);
  geometry::Polyline raw = informed_rrt_star(field, instance.bounds(), a, b, options, report);
  if (!report.solved()) return finish();

  // Ends exactly at the locations: OMPL copies the start and goal states, but make it hold by construction.
  raw.front() = a;
  if (!(raw.back() == b)) raw.push_back(b);
  report.rrt_length_m = geometry::length(raw);
  report.rrt_waypoints = raw.size();
  leg.path = remove_redundant_waypoints(raw, field);
  if (!field.is_clear(std::span<const geometry::Point>(leg.path))) {
    report.status = LegStatus::infeasible;
    report.reason = "post-processed path fails the exact segment test (internal error)";
  }
  return finish();
}

RrtLegs::RrtLegs(const Instance& instance, const GeometryProfiles& profiles, RrtOptions options) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  impl_ = std::make_unique<Impl>(instance, profiles, std::move(options));
}

RrtLegs::RrtLegs(const Instance& instance, RrtOptions options) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  impl_ = std::make_unique<Impl>(instance, std::move(options));
}

RrtLegs::~RrtLegs() = default;

geometry::Polyline RrtLegs::leg(VehicleKind kind, std::size_t from, std::size_t to) const {
  const auto key = std::make_tuple(kind == VehicleKind::air ? 0 : 1, from, to);
  {
    const std::lock_guard<std::mutex> lock(impl_->cache_mutex);
    if (const auto it = impl_->cache.find(key); it != impl_->cache.end()) {
      if (!it->second.report.solved()) throw UnsolvedLeg(it->second.report);
      return it->second.path;
    }
  }
  RrtLeg planned = impl_->plan(kind, from, to);
  const std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  const RrtLeg& kept = impl_->cache.emplace(key, std::move(planned)).first->second;
  if (!kept.report.solved()) throw UnsolvedLeg(kept.report);
  return kept.path;
}

RrtLeg RrtLegs::plan(VehicleKind kind, std::size_t from, std::size_t to) const { return impl_->plan(kind, from, to); }

std::vector<LegReport> RrtLegs::reports() const {
  const std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  std::vector<LegReport> out;
  out.reserve(impl_->cache.size());
  for (const auto& [key, leg] : impl_->cache) out.push_back(leg.report);
  return out;
}

const RrtOptions& RrtLegs::options() const { return impl_->options; }

std::unique_ptr<LegPaths> rrt_legs(const Instance& instance, const RrtOptions& options) {
  return std::make_unique<RrtLegs>(instance, options);
}

}  // namespace rescueplan::paths
