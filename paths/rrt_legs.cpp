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

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace rescueplan::paths {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

geometry::Point point_of(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

// "Is this state clear for this vehicle kind?": the ObstacleField's exact point test, inside the bounds.
class FieldValidityChecker final : public ob::StateValidityChecker {
 public:
  FieldValidityChecker(const ob::SpaceInformationPtr& si, const geometry::ObstacleField& field)
      : ob::StateValidityChecker(si), field_(field) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && field_.is_clear(point_of(state));
  }

 private:
  const geometry::ObstacleField& field_;
};

// Exact for the whole segment (no sampling along it): ObstacleField::is_clear(a, b). The bounds box is
// convex, so a segment between states inside it stays inside.
class FieldMotionValidator final : public ob::MotionValidator {
 public:
  FieldMotionValidator(const ob::SpaceInformationPtr& si, const geometry::ObstacleField& field)
      : ob::MotionValidator(si), field_(field) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool clear = si_->satisfiesBounds(s2) && field_.is_clear(point_of(s1), point_of(s2));
    (clear ? valid_ : invalid_)++;
    return clear;
  }

  // The last valid state by bisection on the exact segment test (RRT* does not call this; other planners do).
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const geometry::Point a = point_of(s1), b = point_of(s2);
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (field_.is_clear(a, a + mid * (b - a)))
        lo = mid;
      else
        hi = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
  }

 private:
  const geometry::ObstacleField& field_;
};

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

// OMPL draws every RNG's seed from one process-wide seed generator. Holding this lock while a leg creates
// and runs its planner, and resetting the generator to the leg's seed first, makes the leg's random stream
// depend on its seed only (as long as nothing else in the process creates OMPL RNGs meanwhile).
std::mutex& ompl_seed_mutex() {
  static std::mutex m;
  return m;
}

// Resets OMPL's global seed generator. OMPL logs an error when seeds were already drawn ("changing seed now
// will not lead to deterministic sampling"): true for RNGs created before, which is why every leg's planner
// is created after its reset; the message is silenced. OMPL's info chatter is silenced while planning.
class OmplLegScope {
 public:
  explicit OmplLegScope(std::uint32_t seed) : lock_(ompl_seed_mutex()), previous_(ompl::msg::getLogLevel()) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(std::max(previous_, ompl::msg::LOG_WARN));
  }
  ~OmplLegScope() { ompl::msg::setLogLevel(previous_); }
  OmplLegScope(const OmplLegScope&) = delete;
  OmplLegScope& operator=(const OmplLegScope&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
  ompl::msg::LogLevel previous_;
};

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

  // Runs InformedRRT* from a to b; on success `report` gets status solved and the RRT* path is returned.
  geometry::Polyline run_rrt(const geometry::ObstacleField& field, geometry::Point a, geometry::Point b,
                             LegReport& report) const;
  RrtLeg plan(VehicleKind kind, std::size_t from, std::size_t to) const;

  const Instance& instance;
  const RrtOptions options;
  const std::unique_ptr<const GeometryProfiles> owned;
  const GeometryProfiles& profiles;

  mutable std::mutex cache_mutex;
  mutable std::map<std::tuple<int, std::size_t, std::size_t>, RrtLeg> cache;
};

geometry::Polyline RrtLegs::Impl::run_rrt(const geometry::ObstacleField& field, geometry::Point a, geometry::Point b,
                                          LegReport& report) const {
  const OmplLegScope scope(report.leg_seed);

  const geometry::Box& box = instance.bounds();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, box.min.x);
  bounds.setHigh(0, box.max.x);
  bounds.setLow(1, box.min.y);
  bounds.setHigh(1, box.max.y);
  space->setBounds(bounds);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FieldValidityChecker>(si, field));
  si->setMotionValidator(std::make_shared<FieldMotionValidator>(si, field));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = a.x;
  start[1] = a.y;
  goal[0] = b.x;
  goal[1] = b.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  auto planner = std::make_shared<og::InformedRRTstar>(si);
  planner->setRange(options.range_factor * geometry::distance(box.min, box.max));
  planner->setGoalBias(options.goal_bias);
  planner->setProblemDefinition(pdef);
  planner->setup();

  std::uint64_t checks = 0;
  const std::uint64_t budget = options.iterations;
  const ob::PlannerTerminationCondition ptc =
      budget > 0 ? ob::PlannerTerminationCondition([&checks, budget] { return checks++ >= budget; })
                 : ob::timedPlannerTerminationCondition(options.time_budget_s);
  planner->solve(ptc);
  report.iterations = planner->numIterations();

  if (!pdef->hasExactSolution()) {
    report.status = LegStatus::timeout;
    report.reason = budget > 0 ? fmt::format("RRT* found no solution within {} iterations", budget)
                               : fmt::format("RRT* found no solution within {} s", options.time_budget_s);
    return {};
  }
  auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
  geometry::Polyline path;
  for (const ob::State* state : solution.getStates()) path.push_back(point_of(state));
  report.status = LegStatus::solved;
  return path;
}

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
  geometry::Polyline raw = run_rrt(field, a, b, report);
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
