#include "paths/informed_rrt_star.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <mutex>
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

}  // namespace

geometry::Polyline informed_rrt_star(const geometry::ObstacleField& field, const geometry::Box& box, geometry::Point a,
                                     geometry::Point b, const RrtOptions& options, LegReport& report) {
  const OmplLegScope scope(report.leg_seed);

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

}  // namespace rescueplan::paths
