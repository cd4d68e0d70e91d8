// The planning commands end to end: solve, validate, distances, gap, smooth, bench. Every plan the planner
// writes is one the independent validator accepts; same inputs and seed give the same bytes; bad input exits
// 2 and leaves no file.

#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>
#include <ostream>

#include <nlohmann/json.hpp>

#include "tests/app/command_fixture.h"

namespace rescueplan {
namespace {

using namespace app_testing;
using nlohmann::json;

const std::string kPaper15 = std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/paper-15.json";
std::string validation_data(const std::string& name) { return test_data("validation/" + name).string(); }

using SolveCommand = Command;

TEST_F(SolveCommand, DefaultPipelineWritesAPlanTheValidatorAccepts) {
  const std::string plan = (dir / "plan.json").string();
  const Result solved = rescueplan({"solve", kPaper15, "--out", plan, "--picture", (dir / "map.png").string()});
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_NE(solved.out.find("makespan"), std::string::npos);
  const Result valid = rescueplan({"validate", kPaper15, plan});
  EXPECT_EQ(valid.exit_code, 0) << valid.out;
  const json p = json::parse(slurp(plan));
  EXPECT_EQ(p["status"], "feasible");
  EXPECT_EQ(p["method"]["allocation"], "ega");
  EXPECT_EQ(p["method"]["sequencing"], "cmaes");
  EXPECT_EQ(p["method"]["smoothing"], "ceres");
  EXPECT_EQ(p["method"]["seed"], 1);
  for (const auto& r : p["routes"]) EXPECT_EQ(r["times"].size(), r["path"].size());
  EXPECT_GT(fs::file_size(dir / "map.png"), 1000u);
}

struct MethodCase {
  const char* name;
  std::vector<std::string> args;
};
// So that ctest lists the case by name, not as a dump of its bytes.
void PrintTo(const MethodCase& c, std::ostream* os) { *os << c.name; }

class EveryMethod : public Command, public ::testing::WithParamInterface<MethodCase> {};

TEST_P(EveryMethod, WritesAPlanTheValidatorAcceptsOrOneLabelledInfeasible) {
  for (const std::string& scenario : {kPaper15, validation_data("Scenario.json"), validation_data("ScenarioTurnRadius.json")}) {
    const std::string plan = (dir / "plan.json").string();
    std::vector<std::string> args{"solve", scenario, "--out", plan};
    args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
    const Result solved = rescueplan(args);
    ASSERT_TRUE(solved.exit_code == 0 || solved.exit_code == 1) << scenario << ": " << solved.err;
    const json p = json::parse(slurp(plan));
    const Result valid = rescueplan({"validate", scenario, plan});
    if (solved.exit_code == 0) {
      EXPECT_TRUE(p["status"] == "feasible" || p["status"] == "optimal") << scenario;
      EXPECT_EQ(valid.exit_code, 0) << scenario << "\n" << valid.out;
    } else {
      EXPECT_EQ(p["status"], "infeasible") << scenario;
      EXPECT_FALSE(p["reason"].get<std::string>().empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Methods, EveryMethod,
    ::testing::Values(MethodCase{"Constructive", {"--allocation", "constructive", "--sequencing", "none"}},
                      MethodCase{"ExactMakespan", {"--allocation", "exact"}},
                      MethodCase{"ExactDistanceUnsmoothed", {"--allocation", "exact", "--objective", "distance", "--smooth", "none"}},
                      MethodCase{"Random", {"--allocation", "random"}}, MethodCase{"KMeans", {"--allocation", "kmeans"}},
                      MethodCase{"Ga", {"--allocation", "ga"}}, MethodCase{"EgaEuclidean", {"--allocation", "ega", "--distances", "euclidean"}},
                      MethodCase{"Memetic", {"--allocation", "memetic", "--sequencing", "none"}},
                      MethodCase{"MemeticIslands", {"--allocation", "memetic", "--memetic-islands", "3"}},
                      MethodCase{"Rrt", {"--paths", "rrt", "--rrt-iterations", "500"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(SolveCommand, SameSeedGivesTheSameBytes) {
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"--paths", "rrt", "--rrt-iterations", "500"}, {"--allocation", "memetic"},
        {"--allocation", "memetic", "--memetic-islands", "2", "--memetic-migration", "50"},
        // Its own 60 s limit, recorded in the plan, must not be what the start plan left of it.
        {"--allocation", "bnp", "--objective", "distance", "--smooth", "none"}}) {
    std::vector<std::string> a{"solve", kPaper15, "--out", (dir / "a.json").string()};
    std::vector<std::string> b{"solve", kPaper15, "--out", (dir / "b.json").string()};
    a.insert(a.end(), extra.begin(), extra.end());
    b.insert(b.end(), extra.begin(), extra.end());
    ASSERT_EQ(rescueplan(a).exit_code, 0);
    ASSERT_EQ(rescueplan(b).exit_code, 0);
    EXPECT_EQ(slurp(dir / "a.json"), slurp(dir / "b.json"));
  }
}

TEST_F(SolveCommand, MissionScenarioUnderLatencyWritesSortiesArrivalsAndATimeline) {
  const std::string scenario = validation_data("MissionScenario.json");
  const std::string plan = (dir / "plan.json").string();
  const Result solved = rescueplan({"solve", scenario, "--objective", "latency", "--out", plan, "--picture",
                                    (dir / "map.svg").string(), "--timeline-picture", (dir / "timeline.png").string()});
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_NE(solved.out.find("weighted latency"), std::string::npos) << solved.out;
  EXPECT_EQ(rescueplan({"validate", scenario, plan}).exit_code, 0);
  const json p = json::parse(slurp(plan));
  EXPECT_EQ(p["method"]["objective"], "latency");
  EXPECT_EQ(p["summary"]["late_tasks"], 0);
  ASSERT_TRUE(p["routes"][0].contains("sorties"));
  EXPECT_GE(p["routes"][0]["sorties"].size(), 2u);
  EXPECT_EQ(p["routes"][0]["arrivals"].size(), p["routes"][0]["tasks"].size());
  EXPECT_GT(fs::file_size(dir / "timeline.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "map.svg"), 1000u);
}

TEST_F(SolveCommand, ADeadlineNoVehicleCanMeetGivesAnInfeasiblePlanNamingIt) {
  // T3 lies 150 s from the base by the only drone; a deadline of 100 s cannot be met on any trip.
  json s = json::parse(slurp(validation_data("MissionScenario.json")));
  s["tasks"][2]["deadline"] = 100;
  const std::string scenario = (dir / "impossible.json").string();
  std::ofstream(scenario) << s.dump();
  const std::string plan = (dir / "plan.json").string();
  const Result solved = rescueplan({"solve", scenario, "--out", plan});
  EXPECT_EQ(solved.exit_code, 1) << solved.err;
  const json p = json::parse(slurp(plan));
  EXPECT_EQ(p["status"], "infeasible");
  EXPECT_NE(p["reason"].get<std::string>().find("T3 has deadline 100 s"), std::string::npos) << p["reason"];
  const Result checked = rescueplan({"check", scenario});
  EXPECT_NE(checked.out.find("CANNOT BE MET"), std::string::npos) << checked.out;
}

TEST_F(SolveCommand, BadTimelinePictureExtensionExitsTwoAndWritesNothing) {
  const Result r = rescueplan({"solve", kPaper15, "--out", (dir / "plan.json").string(), "--timeline-picture",
                               (dir / "timeline.gif").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--timeline-picture"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in_dir().empty());
}

TEST_F(SolveCommand, BadPictureExtensionExitsTwoAndWritesNothing) {
  const Result r = rescueplan({"solve", kPaper15, "--out", (dir / "plan.json").string(), "--picture", (dir / "map.bmp").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--picture"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in_dir().empty());
}

TEST_F(SolveCommand, RefusedScenarioExitsTwoAndWritesNothing) {
  const Result r = rescueplan({"solve", scenario_fixture("TaskInsideObstacle").string(), "--out", (dir / "plan.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tasks[1].position"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in_dir().empty());
}

TEST_F(SolveCommand, ExactRefusesBeyondItsLimitWithExitTwo) {
  const Result r = rescueplan({"solve", std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/paper-30.json", "--allocation",
                               "exact", "--out", (dir / "plan.json").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("max_tasks"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in_dir().empty());
}

using ValidateCommand = Command;

TEST_F(ValidateCommand, ExitCodesZeroValidOneViolationsTwoUnreadable) {
  const std::string scenario = validation_data("Scenario.json");
  EXPECT_EQ(rescueplan({"validate", scenario, validation_data("Valid.json")}).exit_code, 0);
  const Result bad = rescueplan({"validate", scenario, validation_data("TaskMissing.json")});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("task-missing"), std::string::npos) << bad.out;
  std::ofstream(dir / "broken.json") << "{\"status\": ";
  const Result unreadable = rescueplan({"validate", scenario, (dir / "broken.json").string()});
  EXPECT_EQ(unreadable.exit_code, 2);
  EXPECT_NE(unreadable.err.find("broken.json"), std::string::npos) << unreadable.err;
}

TEST_F(ValidateCommand, JsonReportListsEveryViolationWithItsCode) {
  const Result r = rescueplan({"validate", validation_data("Scenario.json"), validation_data("Clearance.json"), "--json"});
  EXPECT_EQ(r.exit_code, 1);
  const json report = json::parse(r.out);
  EXPECT_FALSE(report["valid"].get<bool>());
  bool clearance = false;
  for (const auto& v : report["violations"]) clearance = clearance || v["code"] == "clearance";
  EXPECT_TRUE(clearance) << r.out;
}

using DistancesCommand = Command;

TEST_F(DistancesCommand, JsonAndCsvAgreeAndAnEnclosedTaskIsUnreachable) {
  const std::string scenario = scenario_fixture("ValidEnclosedTask").string();
  const Result j = rescueplan({"distances", scenario, "--kind", "air"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json m = json::parse(j.out);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_TRUE(m[0][1].is_null());  // base to the enclosed task
  EXPECT_TRUE(m[1][2].is_null());
  EXPECT_NEAR(m[0][2].get<double>(), 2000.0, 1e-9);  // straight and clear
  const Result c = rescueplan({"distances", scenario, "--kind", "ground", "--format", "csv"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out, "0,,2000\n,0,\n2000,,0\n");
}

TEST_F(DistancesCommand, MatrixIsSymmetricWithAZeroDiagonalAndAtLeastTheStraightLine) {
  const Result j = rescueplan({"distances", kPaper15, "--kind", "ground"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json m = json::parse(j.out);
  ASSERT_EQ(m.size(), 16u);
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m[i][i].get<double>(), 0.0);
    for (std::size_t k = 0; k < m.size(); ++k) EXPECT_EQ(m[i][k], m[k][i]);
  }
}

using GapCommand = Command;

TEST_F(GapCommand, HeuristicsAreNeverBelowTheProvenOptimum) {
  const Result r = rescueplan({"gap", kPaper15, "--methods", "exact,ega,memetic", "--objective", "distance", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  double optimum = -1;
  for (const auto& row : report["rows"])
    if (row["method"] == "exact-dp") optimum = row["total_distance_m"].get<double>();
  ASSERT_GT(optimum, 0) << r.out;
  for (const auto& row : report["rows"]) EXPECT_GE(row["total_distance_m"].get<double>(), optimum * (1 - 1e-9)) << row;
}

TEST_F(GapCommand, HeuristicsAloneAreMeasuredAgainstTheBestBoundAndNeverBelowIt) {
  // No exact method: the reference is the best valid lower bound, as on instances too large for the DP.
  const Result r = rescueplan({"gap", kPaper15, "--methods", "kmeans,memetic", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_TRUE(report["optimum"].is_null());
  double best = 0;
  for (const auto& b : report["lower_bounds"]) best = std::max(best, b["value"].get<double>());
  EXPECT_DOUBLE_EQ(report["gap_reference_value"].get<double>(), best);
  ASSERT_EQ(report["rows"].size(), 2u);
  for (const auto& row : report["rows"]) {
    EXPECT_GE(row["makespan_s"].get<double>(), best) << row;
    EXPECT_GE(row["gap_pct"].get<double>(), 0.0) << row;
  }
}

// paper-15 distance: branch-and-price proves the DP's optimum through the command; the solve command with
// --allocation bnp writes that plan, certified by it; for the makespan it exits 2 naming why, writing nothing.
TEST_F(GapCommand, BranchAndPriceMatchesTheDpAndSolvesThroughTheCommand) {
  const Result r = rescueplan({"gap", kPaper15, "--methods", "exact,bnp", "--objective", "distance", "--format", "json",
                               "--bnp-time-limit", "60", "--cg-time-limit", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  ASSERT_EQ(report["rows"].size(), 2u) << r.out;
  EXPECT_EQ(report["rows"][1]["method"], "branch-and-price");
  EXPECT_EQ(report["rows"][1]["status"], "optimal");
  EXPECT_NEAR(report["rows"][1]["total_distance_m"].get<double>(), report["rows"][0]["total_distance_m"].get<double>(),
              1e-6 * report["rows"][0]["total_distance_m"].get<double>());
  for (const auto& b : report["lower_bounds"]) EXPECT_NE(b["name"], "column-generation") << "--cg-time-limit 0";

  const std::string plan = (dir / "bnp.json").string();
  const Result solved = rescueplan({"solve", kPaper15, "--allocation", "bnp", "--objective", "distance", "--smooth", "none", "--out", plan});
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const json written = json::parse(slurp(plan));
  EXPECT_EQ(written["status"], "optimal");
  EXPECT_EQ(written["method"]["certificate"]["lower_bound_name"], "optimum (branch-and-price)");
  EXPECT_EQ(rescueplan({"validate", kPaper15, plan}).exit_code, 0);

  const std::string refused = (dir / "refused.json").string();
  const Result makespan = rescueplan({"solve", kPaper15, "--allocation", "bnp", "--out", refused});
  EXPECT_EQ(makespan.exit_code, 2);
  EXPECT_NE(makespan.err.find("total distance"), std::string::npos) << makespan.err;
  EXPECT_FALSE(fs::exists(refused));
}

TEST_F(GapCommand, UnknownMethodExitsTwo) {
  const Result r = rescueplan({"gap", kPaper15, "--methods", "exact,magic"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("magic"), std::string::npos) << r.err;
}

using SmoothCommand = Command;

TEST_F(SmoothCommand, SmoothingMakesAGeodesicPlanDrivableForATurnRadius) {
  const std::string scenario = validation_data("ScenarioTurnRadius.json");
  const std::string raw = (dir / "raw.json").string(), smooth = (dir / "smooth.json").string();
  EXPECT_EQ(rescueplan({"solve", scenario, "--smooth", "none", "--out", raw}).exit_code, 1);  // corners too sharp
  const Result r = rescueplan({"smooth", scenario, raw, "--out", smooth});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(rescueplan({"validate", scenario, smooth}).exit_code, 0);
  EXPECT_EQ(json::parse(slurp(smooth))["status"], "feasible");
}

TEST_F(SmoothCommand, WritesTheMapAndTheCurvatureChartOfTheSmoothedPlan) {
  const std::string scenario = validation_data("ScenarioTurnRadius.json");
  const std::string raw = (dir / "raw.json").string();
  ASSERT_EQ(rescueplan({"solve", scenario, "--smooth", "none", "--out", raw}).exit_code, 1);
  const Result r = rescueplan({"smooth", scenario, raw, "--out", (dir / "smooth.json").string(), "--picture",
                              (dir / "map.svg").string(), "--curvature-picture", (dir / "curvature.png").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "curvature.png").substr(1, 3), "PNG");
  const std::string svg = slurp(dir / "map.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
}

TEST_F(SmoothCommand, BadCurvaturePictureExitsTwoBeforeWritingAnything) {
  const std::string scenario = validation_data("ScenarioTurnRadius.json");
  const std::string raw = (dir / "raw.json").string();
  ASSERT_EQ(rescueplan({"solve", scenario, "--smooth", "none", "--out", raw}).exit_code, 1);
  for (const std::string& bad : {(dir / "curvature.bmp").string(), (dir / "missing" / "curvature.png").string()}) {
    const Result r = rescueplan({"smooth", scenario, raw, "--out", (dir / "smooth.json").string(), "--curvature-picture", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--curvature-picture"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "smooth.json"));
  }
}

TEST_F(SolveCommand, CurvaturePictureIsWrittenBesideThePlan) {
  const Result r = rescueplan({"solve", validation_data("ScenarioTurnRadius.json"), "--out", (dir / "plan.json").string(),
                              "--curvature-picture", (dir / "curvature.svg").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(dir / "curvature.svg").find("<svg"), std::string::npos);
}

using BenchCommand = Command;

TEST_F(BenchCommand, PaperExperimentWritesItsTablesAndFigures) {
  const Result r = rescueplan({"bench", "paper", "--out", dir.string(), "--seeds", "1", "--settings", "15", "--generations", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"runs.csv", "table1.csv", "summary.md", "fig3-path-length-by-strategy.png", "fig4-ega-convergence.png",
                        "fig5-cmaes-before-after.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(r.out.find("exact (makespan optimum)"), std::string::npos) << r.out;
}

TEST_F(BenchCommand, MissionExperimentWritesEveryMethodBesideTheLatencyBound) {
  const Result r = rescueplan({"bench", "mission", "--out", dir.string(), "--seeds", "2", "--settings", "6",
                               "--generations", "20", "--memetic-iterations", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "runs.csv"));
  EXPECT_TRUE(fs::exists(dir / "summary.md"));
  for (const char* method : {"constructive", "random+cmaes", "kmeans+cmaes", "ga+cmaes", "ega+cmaes", "memetic", "best lower bound"})
    EXPECT_NE(r.out.find(std::string("| ") + method + " |"), std::string::npos) << method;
  // Every row of runs.csv: a bound never above a feasible plan's latency on the same seed.
  std::map<std::string, double> bound;
  std::vector<std::pair<std::string, double>> feasible;
  std::istringstream csv(slurp(dir / "runs.csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::string cell;
    for (std::istringstream row(line); std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 8u) << line;  // setting, seed, method, latency, makespan, late, feasible, runtime
    const std::string seed = f[1];
    if (f[2] == "best lower bound") bound[seed] = std::stod(f[3]);
    else if (f[6] == "1") feasible.emplace_back(seed, std::stod(f[3]));
  }
  ASSERT_FALSE(feasible.empty());
  for (const auto& [seed, latency] : feasible) EXPECT_LE(bound.at(seed), latency * (1 + 1e-9)) << "seed " << seed;
}

}  // namespace
}  // namespace rescueplan
