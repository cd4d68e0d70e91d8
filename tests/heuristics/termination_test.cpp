#include "formulation/termination.h"

#include <gtest/gtest.h>

namespace rescueplan {
namespace {

using Clock = Termination::Clock;

TEST(Termination, NeverStopsByDefault) {
  const Termination none;
  EXPECT_TRUE(none.never());
  EXPECT_FALSE(none({1'000'000, 1'000'000}));
  EXPECT_FALSE(none.earliest_deadline());
  EXPECT_TRUE(Termination::after_seconds(0.0).never());
  EXPECT_TRUE(Termination::after_no_improvement(0).never());
}

TEST(Termination, CountersStopAtTheirBudgetWithTheirReason) {
  const Termination t = Termination::after_iterations(10) || Termination::after_no_improvement(3);
  EXPECT_FALSE(t({9, 2}));
  EXPECT_EQ(t.reason({10, 0}), "max_iterations");
  EXPECT_EQ(t.reason({4, 3}), "no_improvement");
  EXPECT_EQ(t.reason({10, 3}), "max_iterations");  // ||: the first from the left
  EXPECT_EQ(Termination::after_iterations(0).reason({0, 0}), "max_iterations");
}

TEST(Termination, AndNeedsBoth) {
  const Termination t = Termination::after_iterations(5) && Termination::after_no_improvement(2, "stall");
  EXPECT_FALSE(t({5, 1}));
  EXPECT_FALSE(t({4, 2}));
  EXPECT_EQ(t.reason({5, 2}), "stall");
  EXPECT_FALSE(t.earliest_deadline());
}

TEST(Termination, DeadlinesCompareWithTheSteadyClock) {
  const auto now = Clock::now();
  const Termination passed = Termination::deadline(now);
  const Termination later = Termination::deadline(now + std::chrono::hours(1));
  EXPECT_EQ(passed.reason({}), "time_limit");
  EXPECT_FALSE(later({}));
  const Termination either = later || passed || Termination::after_iterations(3);
  EXPECT_EQ(either.earliest_deadline(), now);
  EXPECT_LE(*either.seconds_left(), 0.0);
  EXPECT_GT(*later.seconds_left(), 3500.0);
  // A deadline under && alone does not stop the run, so it is no deadline for a solver that takes seconds.
  EXPECT_FALSE((passed && Termination::after_iterations(3)).earliest_deadline());
}

}  // namespace
}  // namespace rescueplan
