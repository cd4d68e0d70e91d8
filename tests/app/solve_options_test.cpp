// The command-line options of solve, gap and generate mean what their help says: each method's own
// defaults, the sequencing default per method, the certificate a plan carries, the seeds accepted, gap's
// exit code, and the time limit.

#include <sys/wait.h>

#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "tests/app/command_fixture.h"

namespace rescueplan {
namespace {

using namespace app_testing;
using nlohmann::json;

const std::string kPaper15 = std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/paper-15.json";
const std::string kSmall = test_data("validation/Scenario.json").string();

using SolveOptions = Command;

TEST_F(SolveOptions, GaRunsWithTheGaMutationRateAndEgaWithItsOwn) {
  const std::string plan = (dir / "plan.json").string();
  ASSERT_EQ(rescueplan({"solve", kSmall, "--allocation", "ga", "--generations", "5", "--smooth", "none", "--out", plan}).exit_code, 0);
  EXPECT_DOUBLE_EQ(json::parse(slurp(plan))["method"]["ga.mutation_rate"].get<double>(), 0.2);
  ASSERT_EQ(rescueplan({"solve", kSmall, "--allocation", "ega", "--generations", "5", "--smooth", "none", "--out", plan}).exit_code, 0);
  EXPECT_DOUBLE_EQ(json::parse(slurp(plan))["method"]["ega.mutation_rate"].get<double>(), 0.5);
  ASSERT_EQ(rescueplan({"solve", kSmall, "--allocation", "ga", "--generations", "5", "--mutation-rate", "0.3", "--smooth",
                        "none", "--out", plan})
                .exit_code,
            0);
  const json p = json::parse(slurp(plan));
  EXPECT_DOUBLE_EQ(p["method"]["ga.mutation_rate"].get<double>(), 0.3);
  EXPECT_EQ(p["method"]["ga.max_generations"], 5);
}

TEST_F(SolveOptions, SwapStarIsOnByDefaultAndCanBeTurnedOff) {
  const std::string plan = (dir / "plan.json").string();
  for (const bool off : {false, true}) {
    std::vector<std::string> args{"solve", kSmall, "--allocation", "memetic", "--memetic-iterations", "50", "--smooth", "none", "--out", plan};
    if (off) {
      args.push_back("--memetic-swap-star");
      args.push_back("false");
    }
    ASSERT_EQ(rescueplan(args).exit_code, 0);
    EXPECT_EQ(json::parse(slurp(plan))["method"]["memetic.swap_star"].get<bool>(), !off);
  }
  EXPECT_EQ(rescueplan({"solve", kSmall, "--allocation", "memetic", "--memetic-swap-star", "maybe", "--out", plan}).exit_code, 2);
}

TEST_F(SolveOptions, ExactIsNotResequencedByDefaultAndSaysOptimal) {
  const std::string plan = (dir / "plan.json").string();
  const Result r = rescueplan({"solve", kSmall, "--allocation", "exact", "--out", plan});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json p = json::parse(slurp(plan));
  EXPECT_EQ(p["status"], "optimal");
  EXPECT_EQ(p["method"]["sequencing"], "none");
  for (const char* method : {"memetic", "constructive"}) {
    ASSERT_LE(rescueplan({"solve", kSmall, "--allocation", method, "--smooth", "none", "--out", plan}).exit_code, 1) << method;
    EXPECT_EQ(json::parse(slurp(plan))["method"]["sequencing"], "none") << method;
  }
  for (const char* method : {"ega", "ga", "kmeans", "random"}) {
    ASSERT_LE(rescueplan({"solve", kSmall, "--allocation", method, "--smooth", "none", "--out", plan}).exit_code, 1) << method;
    EXPECT_EQ(json::parse(slurp(plan))["method"]["sequencing"], "cmaes") << method;
  }
  ASSERT_EQ(rescueplan({"solve", kSmall, "--allocation", "exact", "--sequencing", "cmaes", "--smooth", "none", "--out", plan}).exit_code, 0);
  EXPECT_EQ(json::parse(slurp(plan))["method"]["sequencing"], "cmaes");
}

TEST_F(SolveOptions, AnExactPlanCarriesItsCertificateThroughSmoothing) {
  const std::string plan = (dir / "plan.json").string(), smoothed = (dir / "smoothed.json").string();
  const Result r = rescueplan({"solve", kPaper15, "--allocation", "exact", "--smooth", "none", "--out", plan});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("gap 0.00 %"), std::string::npos) << r.out;
  const json p = json::parse(slurp(plan));
  const json& c = p["method"]["certificate"];
  EXPECT_EQ(c["objective"], "makespan");
  EXPECT_EQ(c["model"], "geodesic");
  EXPECT_EQ(c["lower_bound_name"], "optimum (exact DP)");
  EXPECT_DOUBLE_EQ(c["objective_value"].get<double>(), c["lower_bound"].get<double>());
  EXPECT_DOUBLE_EQ(c["gap_pct"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(p["summary"]["makespan_s"].get<double>(), c["objective_value"].get<double>());  // geodesic legs

  // Smoothing changes the plan's figures (a speed profile is slower than cruise speed throughout), not the proof.
  ASSERT_EQ(rescueplan({"smooth", kPaper15, plan, "--out", smoothed}).exit_code, 0);
  const json s = json::parse(slurp(smoothed));
  EXPECT_EQ(s["method"]["certificate"], c);
  EXPECT_GT(s["summary"]["makespan_s"].get<double>(), c["objective_value"].get<double>());
  EXPECT_EQ(rescueplan({"validate", kPaper15, smoothed}).exit_code, 0);
}

TEST_F(SolveOptions, AHeuristicPlanIsCertifiedByAValidLowerBound) {
  const std::string plan = (dir / "plan.json").string();
  for (const char* objective : {"makespan", "distance"}) {
    const Result r = rescueplan({"solve", kPaper15, "--allocation", "kmeans", "--objective", objective, "--out", plan});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json c = json::parse(slurp(plan))["method"]["certificate"];
    EXPECT_EQ(c["objective"], objective);
    EXPECT_NE(c["lower_bound_name"], "optimum (exact DP)");
    EXPECT_LE(c["lower_bound"].get<double>(), c["objective_value"].get<double>());
    const double gap = 100 * (c["objective_value"].get<double>() - c["lower_bound"].get<double>()) / c["lower_bound"].get<double>();
    EXPECT_NEAR(c["gap_pct"].get<double>(), gap, 1e-9);
  }
}

TEST_F(SolveOptions, IslandCountsAndMigrationIntervalsOutOfRangeAreRefused) {
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"--memetic-islands", "0"}, {"--memetic-islands", "65"}, {"--memetic-islands", "two"},
           {"--memetic-migration", "0"}, {"--memetic-migration", "-5"}}) {
    std::vector<std::string> args{"solve", kSmall, "--allocation", "memetic", "--out", (dir / "plan.json").string()};
    args.insert(args.end(), bad.begin(), bad.end());
    const Result s = rescueplan(args);
    EXPECT_EQ(s.exit_code, 2) << bad[0] << " " << bad[1];
    EXPECT_NE(s.err.find(bad[0]), std::string::npos) << s.err;
  }
  EXPECT_TRUE(files_in_dir().empty());
}

// A count or limit out of range is refused with a sentence that says what it must be, not CLI11's range
// printed in full ("Value 0 not in range 0.000000 to 1797693134862315...").
TEST_F(SolveOptions, NumbersOutOfRangeAreRefusedSayingWhatTheyMustBe) {
  struct Bad {
    std::vector<std::string> option;
    std::string says;
  };
  for (const Bad& bad : std::vector<Bad>{{{"--memetic-iterations", "0"}, "--memetic-iterations: must be above 0, got 0"},
                                         {{"--memetic-stall", "-3"}, "--memetic-stall: must be above 0, got -3"},
                                         {{"--time-limit", "-1"}, "--time-limit: must be 0 or above, got -1"},
                                         {{"--time-limit", "1e999"}, "--time-limit: expected a finite number, got 1e999"},
                                         {{"--rrt-time", "soon"}, "--rrt-time: expected a finite number, got soon"}}) {
    std::vector<std::string> args{"solve", kSmall, "--allocation", "memetic", "--out", (dir / "plan.json").string()};
    args.insert(args.end(), bad.option.begin(), bad.option.end());
    const Result s = rescueplan(args);
    EXPECT_EQ(s.exit_code, 2) << bad.says;
    EXPECT_NE(s.err.find(bad.says), std::string::npos) << s.err;
    EXPECT_EQ(s.err.find("not in range"), std::string::npos) << s.err;
  }
  EXPECT_TRUE(files_in_dir().empty());
}

TEST_F(SolveOptions, SeedsOutsideZeroToTwoToTheSixtyFourAreRefused) {
  for (const char* bad : {"-1", "18446744073709551616", "1e23", "1.5", "", "+3", " 7"}) {
    const Result s = rescueplan({"solve", kSmall, "--seed", bad, "--out", (dir / "plan.json").string()});
    EXPECT_EQ(s.exit_code, 2) << bad;
    EXPECT_NE(s.err.find("--seed"), std::string::npos) << bad << ": " << s.err;
    const Result g = rescueplan({"generate", "--tasks", "3", "--obstacles", "0", "--seed", bad});
    EXPECT_EQ(g.exit_code, 2) << bad;
    EXPECT_NE(g.err.find("--seed"), std::string::npos) << bad << ": " << g.err;
    const Result gap = rescueplan({"gap", kSmall, "--methods", "kmeans", "--seed", bad});
    EXPECT_EQ(gap.exit_code, 2) << bad;
  }
  EXPECT_TRUE(files_in_dir().empty());
  const std::string plan = (dir / "plan.json").string();
  ASSERT_EQ(rescueplan({"solve", kSmall, "--allocation", "random", "--smooth", "none", "--seed", "18446744073709551615", "--out", plan}).exit_code, 0);
  EXPECT_NE(slurp(plan).find("\"seed\": 18446744073709551615"), std::string::npos);
  EXPECT_EQ(json::parse(slurp(plan))["method"]["seed"].get<std::uint64_t>(), 18446744073709551615u);
  ASSERT_EQ(rescueplan({"solve", kSmall, "--allocation", "random", "--smooth", "none", "--seed", "0", "--out", plan}).exit_code, 0);
  EXPECT_EQ(json::parse(slurp(plan))["method"]["seed"], 0);
  EXPECT_EQ(rescueplan({"generate", "--tasks", "3", "--obstacles", "0", "--seed", "18446744073709551615"}).exit_code, 0);
}

using GapOptions = Command;

TEST_F(GapOptions, CbcIsNotRunByDefaultButOnRequest) {
  const Result r = rescueplan({"gap", kSmall, "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  bool exact = false;
  const json report = json::parse(r.out);
  for (const auto& row : report["rows"]) {
    EXPECT_NE(row["method"], "milp-cbc");
    exact = exact || row["method"] == "exact-dp";
  }
  EXPECT_TRUE(exact);
  const Result m = rescueplan({"gap", kSmall, "--methods", "milp", "--format", "json"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(json::parse(m.out)["rows"][0]["method"], "milp-cbc");
}

TEST_F(GapOptions, ExitsOneWhenEveryMethodIsInfeasible) {
  const Result r = rescueplan({"gap", scenario_fixture("ValidOverloadedFleet").string(), "--methods", "exact,kmeans,memetic"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;
}

TEST_F(SolveOptions, TheTimeLimitCoversTheWholeCommand) {
  const Result help = rescueplan({"solve", "--help"});
  EXPECT_NE(help.out.find("seconds for the whole command"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("memetic"), std::string::npos);
  // An allocation that would run for minutes, stopped at its share of the limit (most of it without
  // smoothing, docs/time-limits.md): the whole command ends by the limit.
  const double limit = 3.0;
  const auto start = std::chrono::steady_clock::now();
  const Result r = rescueplan({"solve", kPaper15, "--allocation", "memetic", "--memetic-iterations", "100000000",
                               "--memetic-stall", "100000000", "--time-limit", "3", "--smooth", "none", "--out",
                               (dir / "plan.json").string()});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(wall, limit * 0.5);
  EXPECT_LE(wall, limit + 3.0) << "process start and the last steps of the stages after the allocation";
}

}  // namespace
}  // namespace rescueplan
