// Time limits hold: the `rescueplan` child's wall time stays within 10 % of the --time-limit asked for,
// plus a fixed allowance (process start, the last step of a stage that reads the clock between steps, a
// loaded machine). These tests measure that the limit is read, not the speed of the machine.

#include <chrono>

#include <nlohmann/json.hpp>

#include "tests/app/command_fixture.h"

namespace rescueplan {
namespace {

using namespace app_testing;
using nlohmann::json;

// What a small run spends outside any stage's clock (process start; validation and writing, which always
// run): about 0.5-1 s on paper-15 alone on the machine, twice that with a build beside it.
constexpr double setup_allowance_s = 2.5;
// The same for the whole-command runs at 200 tasks below, where the limit also ends CMA-ES between
// generations, the bounds between steps and Ceres between iterations, and the plan written is a few MB.
constexpr double whole_command_allowance_s = 2.0;

// A fleet that can carry its load: the memetic search runs until the limit (its local search used to cycle
// past any limit on such 30-task fleets, at large penalty weights).
const std::string kFeasible30 = test_data("regressions/memetic-time-limit-feasible-30.json").string();
// No plan exists (the fleet carries 175 of the 196.6 kg asked): there the memetic used to run for minutes
// past a 15 s limit; now no method searches at all, the plan says why at once.
const std::string kInfeasible30 = test_data("regressions/memetic-time-limit-infeasible-30.json").string();
const std::string kPaper15 = std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/paper-15.json";
// Two drones of 5 kg, one sortie each, and three 3 kg tasks each reachable alone by its deadline but not
// two together: every plan of all three is infeasible, so a replan relaxes the remaining problem and solves
// it again three times (the deadlines of the late tasks, the rest, then one task left out).
const std::string kThreeTasksTwoPayloads = test_data("replanning/three-tasks-two-payloads.json").string();
// What a replan of three tasks spends outside its clock: process start (the dynamic linker, about 0.1 s)
// and exit, on a loaded machine.
constexpr double replan_allowance_s = 1.0;

class TimeLimit : public Command {
 protected:
  // Runs the command and returns its wall time in seconds.
  double timed(const std::vector<std::string>& args) {
    const auto start = std::chrono::steady_clock::now();
    result = rescueplan(args);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  Result result;
};

// 200 tasks, 96 vehicles: large enough that the stages after the allocation matter. Before --time-limit
// bounded the whole command, `solve --time-limit 3` on it ended after 35 s (CMA-ES and smoothing unbounded).
class WholeCommandTimeLimit : public TimeLimit {
 protected:
  void SetUp() override {
    TimeLimit::SetUp();
    scenario = (dir / "g200.json").string();
    const Result made = rescueplan({"generate", "--tasks", "200", "--uavs", "64", "--ugvs", "32", "--obstacles", "30",
                                    "--seed", "1", "--out", scenario});
    ASSERT_EQ(made.exit_code, 0) << made.err;
  }
  // Solves with `args` under a 4 s limit: ends within it, writes a plan the validator accepts.
  void expect_within_the_limit(std::vector<std::string> args) {
    const double limit_s = 4.0;
    const std::string plan = (dir / "plan.json").string();
    args.insert(args.begin(), {"solve", scenario, "--time-limit", "4", "--out", plan});
    const double wall_s = timed(args);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_LE(wall_s, 1.1 * limit_s + whole_command_allowance_s) << result.err;
    const Result checked = rescueplan({"validate", scenario, plan});
    EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;
    const json p = json::parse(slurp(plan));
    EXPECT_EQ(p["method"]["time_limit_s"], 4.0);
  }
  std::string scenario;
};

TEST_F(WholeCommandTimeLimit, TheDefaultSolveWithCmaesAndSmoothingEndsWithinTheLimit) {
  expect_within_the_limit({});
}

TEST_F(WholeCommandTimeLimit, TheMemeticWithSmoothingEndsWithinTheLimit) {
  expect_within_the_limit({"--allocation", "memetic"});
}

TEST_F(WholeCommandTimeLimit, TheMemeticWithoutSmoothingEndsWithinTheLimit) {
  expect_within_the_limit({"--allocation", "memetic", "--smooth", "none"});
}

TEST_F(TimeLimit, MemeticStopsAtTheLimit) {
  const double limit_s = 3.0;
  const std::string plan = (dir / "plan.json").string();
  // Only the limit may stop it: a quick machine makes the default stall (4,000 offspring without a better
  // plan) on these 30 tasks in under 3 s, and the run then ends by that instead.
  const double wall_s = timed({"solve", kFeasible30, "--allocation", "memetic", "--time-limit", "3", "--memetic-iterations",
                               "100000000", "--memetic-stall", "100000000", "--smooth", "none", "--out", plan});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_LE(wall_s, 1.1 * limit_s + setup_allowance_s);
  const json p = json::parse(slurp(plan));
  EXPECT_EQ(p["method"]["stop_reason"], "time_limit");
  EXPECT_EQ(p["method"]["time_limit_s"], 3.0);
}

TEST_F(TimeLimit, MemeticOnAnInfeasibleFleetWritesItsInfeasiblePlanAtOnce) {
  const std::string plan = (dir / "plan.json").string();
  const double wall_s = timed({"solve", kInfeasible30, "--allocation", "memetic", "--time-limit", "15", "--smooth",
                               "none", "--out", plan});
  EXPECT_EQ(result.exit_code, 1) << result.err;  // an infeasible plan is written
  EXPECT_LE(wall_s, setup_allowance_s + 1.0);
  const json p = json::parse(slurp(plan));
  EXPECT_EQ(p["status"], "infeasible");
  EXPECT_NE(p["reason"].get<std::string>().find("exceeds what the whole fleet can carry"), std::string::npos) << p["reason"];
}

// Before the replan held one deadline, each solve again took another whole limit: 3.4 s with --time-limit 1
// on this case. The memetic is stopped by the clock alone, so without the one deadline each solve would
// run its whole limit.
TEST_F(TimeLimit, ReplanThatSolvesTheRemainingProblemAgainEndsWithinTheLimit) {
  const double limit_s = 2.0;
  const std::string plan0 = (dir / "plan-0.json").string();
  const std::string plan1 = (dir / "plan-1.json").string();
  const Result first = rescueplan({"solve", kThreeTasksTwoPayloads, "--allocation", "constructive", "--smooth", "none", "--out", plan0});
  ASSERT_EQ(first.exit_code, 1) << first.err;  // no plan serves all three: the greedy one leaves C out
  const double wall_s = timed({"replan", kThreeTasksTwoPayloads, plan0, "--at", "0", "--allocation", "memetic",
                               "--objective", "latency", "--memetic-iterations", "100000000", "--memetic-stall",
                               "100000000", "--time-limit", "2", "--out", plan1});
  EXPECT_NE(result.exit_code, 2) << result.err;
  EXPECT_LE(wall_s, 1.05 * limit_s + replan_allowance_s) << result.out;
  const json p = json::parse(slurp(plan1));
  EXPECT_GE(p["method"]["replan.solves"].get<int>(), 3) << "the case solves the remaining problem again";
  EXPECT_EQ(p["method"]["time_limit_s"], 2.0);
}

// CBC's own limit is read at its main tree's nodes only; the deadline handler stops root cuts and heuristics.
TEST_F(TimeLimit, MilpStopsAtTheLimit) {
  const double limit_s = 3.0;
  const std::string plan = (dir / "plan.json").string();
  const double wall_s = timed({"solve", kPaper15, "--allocation", "milp", "--time-limit", "3", "--smooth", "none",
                               "--out", plan});
  EXPECT_NE(result.exit_code, 2) << result.err;
  EXPECT_LE(wall_s, 1.1 * limit_s + setup_allowance_s);
  const json p = json::parse(slurp(plan));
  EXPECT_EQ(p["method"]["time_limit_s"], 3.0);
  EXPECT_FALSE(p["method"].contains("milp.max_nodes"));
}

}  // namespace
}  // namespace rescueplan
