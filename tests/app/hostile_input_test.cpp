// Hostile command lines and files, run through the `rescueplan` binary: every one exits 2 at once with a
// short message naming the option or field, and nothing is written, replaced or overwritten. Each run has
// a time limit (timeout(1)), so that a regression to reading a pipe or a huge instance fails instead of
// hanging the suite.

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/command_fixture.h"

namespace rescueplan {
namespace {

using namespace app_testing;

class Hostile : public Command {
 protected:
  // The command under `timeout`: exit 124 when it had to be stopped.
  Result run(const std::vector<std::string>& args, int seconds = 60) const {
    std::string command = "timeout " + std::to_string(seconds) + " " + quoted(RESCUEPLAN_BINARY);
    for (const std::string& a : args) command.append(" ").append(quoted(a));
    command.append(" >").append(quoted((captured / "stdout").string()));
    command.append(" 2>").append(quoted((captured / "stderr").string()));
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(captured / "stdout");
    r.err = slurp(captured / "stderr");
    return r;
  }

  // A copy of a fixture in the test's folder, which the command may then be asked to overwrite.
  fs::path copy_of(const fs::path& fixture, const std::string& name) const {
    fs::copy_file(fixture, dir / name);
    return dir / name;
  }

  static void expect_refused(const Result& r, const std::string& expected) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "stderr: " << r.err.substr(0, 2000) << "\nexpected: " << expected;
    EXPECT_LT(r.err.size(), 1000u) << r.err.substr(0, 2000);
  }
};

const std::string kValid = scenario_fixture("Valid").string();
const std::vector<std::string> kFastSolve{"--allocation", "constructive", "--smooth", "none"};

std::vector<std::string> solve(const std::vector<std::string>& extra, const std::string& scenario = kValid) {
  std::vector<std::string> args{"solve", scenario};
  args.insert(args.end(), kFastSolve.begin(), kFastSolve.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// --- outputs -------------------------------------------------------------------------------------------

TEST_F(Hostile, OutputThatIsAPipeIsRefusedAndKept) {
  const fs::path pipe = dir / "plan.json";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  expect_refused(run(solve({"--out", pipe.string()})), "--out " + pipe.string() + ": exists and is not a regular file");
  EXPECT_TRUE(fs::is_fifo(pipe));
  EXPECT_EQ(files_in_dir(), std::vector<std::string>{"plan.json"});
}

// The rename would put a regular file where the device was; as root, `--out /dev/null` would break the
// system. A copy of /dev/null made in the test's folder (only root may make one) stands for it.
TEST_F(Hostile, OutputThatIsADeviceIsRefusedAndKept) {
  const fs::path null_copy = dir / "null";
  if (::mknod(null_copy.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) GTEST_SKIP() << "mknod needs root";
  expect_refused(run(solve({"--out", null_copy.string()})), "exists and is not a regular file");
  EXPECT_TRUE(fs::is_character_file(null_copy));
  expect_refused(run({"generate", "--tasks", "3", "--obstacles", "0", "--out", null_copy.string()}),
                 "exists and is not a regular file");
  EXPECT_TRUE(fs::is_character_file(null_copy));
}

TEST_F(Hostile, SolveOntoItsOwnScenarioIsRefused) {
  const fs::path scenario = copy_of(kValid, "in.json");
  const std::string before = slurp(scenario);
  expect_refused(run(solve({"--out", scenario.string()}, scenario.string())), "refusing to overwrite an input");
  // The same file through "..", and through a hard link.
  fs::create_directory(dir / "sub");
  const std::string via_dots = (dir / "sub" / ".." / "in.json").string();
  expect_refused(run(solve({"--out", via_dots}, scenario.string())), "refusing to overwrite an input");
  fs::create_hard_link(scenario, dir / "link.json");
  expect_refused(run(solve({"--out", (dir / "link.json").string()}, scenario.string())), "refusing to overwrite an input");
  EXPECT_EQ(slurp(scenario), before);
}

TEST_F(Hostile, SmoothOntoItsPlanOrScenarioIsRefused) {
  const fs::path scenario = copy_of(test_data("validation/Scenario.json"), "scenario.json");
  const fs::path plan = copy_of(test_data("validation/Valid.json"), "plan.json");
  const std::string scenario_before = slurp(scenario), plan_before = slurp(plan);
  expect_refused(run({"smooth", scenario.string(), plan.string(), "--out", plan.string()}), "refusing to overwrite an input");
  expect_refused(run({"smooth", scenario.string(), plan.string(), "--out", scenario.string()}), "refusing to overwrite an input");
  fs::create_directory(dir / "sub");
  expect_refused(run({"smooth", scenario.string(), plan.string(), "--out", (dir / "sub" / ".." / "plan.json").string()}),
                 "refusing to overwrite an input");
  EXPECT_EQ(slurp(scenario), scenario_before);
  EXPECT_EQ(slurp(plan), plan_before);
}

TEST_F(Hostile, PictureThatIsAFolderIsRefusedBeforeThePlanIsWritten) {
  fs::create_directory(dir / "map.png");
  expect_refused(run(solve({"--out", (dir / "plan.json").string(), "--picture", (dir / "map.png").string()})),
                 "--picture " + (dir / "map.png").string() + ": is a folder, not a file");
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
}

TEST_F(Hostile, TwoOutputsOnOnePathAreRefused) {
  const std::string both = (dir / "p.png").string();
  expect_refused(run(solve({"--out", both, "--picture", both})), "--picture " + both + ": is also the output of --out " + both);
  EXPECT_EQ(files_in_dir(), std::vector<std::string>{});
}

TEST_F(Hostile, OutputThatIsAFolderIsRefused) {
  expect_refused(run(solve({"--out", dir.string()})), "--out " + dir.string() + ": is a folder, not a file");
}

TEST_F(Hostile, EmptyOutputPathIsRefused) {
  expect_refused(run(solve({"--out", ""})), "must not be empty");
  expect_refused(run({"generate", "--tasks", "3", "--obstacles", "0", "--out", ""}), "must not be empty");
  EXPECT_EQ(files_in_dir(), std::vector<std::string>{});
}

TEST_F(Hostile, BenchOutputThatIsAFileIsRefusedAtOnce) {
  const fs::path file = copy_of(kValid, "results");
  expect_refused(run({"bench", "paper", "--out", file.string(), "--seeds", "1", "--settings", "15"}, 30),
                 "exists and is not a folder");
}

// --- inputs --------------------------------------------------------------------------------------------

TEST_F(Hostile, ScenarioThatIsAPipeIsRefusedWithoutReading) {
  const fs::path pipe = dir / "scenario.json";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  expect_refused(run({"check", pipe.string()}, 20), pipe.string() + ": is not a regular file");
  expect_refused(run(solve({}, pipe.string()), 20), pipe.string() + ": is not a regular file");
}

TEST_F(Hostile, VehicleCountOverTheFleetLimitIsRefusedAtOnce) {
  const std::string vrp = test_data("benchmarks/cvrp/P-n16-k8.vrp").string();
  for (const char* count : {"1001", "2147483647"}) {
    SCOPED_TRACE(count);
    expect_refused(run({"check", vrp, "--vehicles", count}, 20), "--vehicles");
  }
  expect_refused(run({"check", scenario_fixture("CountOverFleetLimit").string()}, 20),
                 "vehicle_types[0].count: must be between 0 and 1000, got 1001");
}

TEST_F(Hostile, HugeCountsInABenchmarkNameOrCommentNameTheirField) {
  const std::string name = test_data("benchmarks/x-k99999999999.vrp").string();
  expect_refused(run({"check", name}), name + ": file name (-k): vehicle count \"99999999999\"");
  const std::string comment = test_data("benchmarks/TrucksBeyondInt.vrp").string();
  expect_refused(run({"check", comment}), comment + ": COMMENT (No of trucks): vehicle count \"99999999999\"");
}

TEST_F(Hostile, ExplicitMatrixFarShortOfItsDimensionIsRefusedAtOnce) {
  const std::string tsp = test_data("benchmarks/ExplicitDimensionFarAboveWeights.tsp").string();
  expect_refused(run({"check", tsp}, 20), tsp + ": EDGE_WEIGHT_SECTION: expected 100020001 weights");
}

TEST_F(Hostile, DuplicateKeysAreRefusedNamingThem) {
  const std::string radius = scenario_fixture("DuplicateKeyRadius").string();
  expect_refused(run({"check", radius}), radius + ": obstacles[0].radius: duplicate key");
  const std::string tasks = scenario_fixture("DuplicateKeyTasks").string();
  expect_refused(run(solve({"--out", (dir / "plan.json").string()}, tasks)), tasks + ": tasks: duplicate key");
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  const std::string plan = test_data("plans/DuplicateVehicle.json").string();
  expect_refused(run({"validate", kValid, plan}), plan + ": routes[0].vehicle: duplicate key");
}

TEST_F(Hostile, UnknownFieldsAreWarnedAboutOneALine) {
  const std::string scenario = scenario_fixture("ValidWithUnknownFields").string();
  const Result r = run({"check", scenario, "--distances", "euclidean"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "warning: " + scenario + ": tasks[2].dead_line: unknown field, ignored\n" + "warning: " + scenario +
                       ": vehicle_types[0].colour: unknown field, ignored\n" + "warning: " + scenario +
                       ": comment: unknown field, ignored\n");
  const Result medical = run({"check", scenario_fixture("ValidWithMedicalMissionFields").string(), "--distances", "euclidean"});
  EXPECT_EQ(medical.exit_code, 0) << medical.err;
  EXPECT_EQ(medical.err, "");
}

TEST_F(Hostile, MessagesStayShort) {
  const std::string nested = test_data("hostile/DeeplyNestedArray.json").string();
  expect_refused(run({"check", nested}), "malformed JSON");
  const std::string huge = scenario_fixture("HugeCoordinate").string();
  expect_refused(run({"check", huge}), huge + ": bounds: (1e+308, 1000): coordinates must be within +-1e+09 m");
  const std::string long_id = scenario_fixture("LongDuplicateTaskId").string();
  expect_refused(run({"check", long_id}), "more characters)");
}

TEST_F(Hostile, BenchSettingThatIsNoTaskCountIsRefused) {
  for (const std::string bad : {"99999999999", "15,x", "0", "15,,30"}) {
    const Result r = run({"bench", "paper", "--out", (dir / "bench").string(), "--seeds", "1", "--settings", bad}, 30);
    expect_refused(r, "--settings");
  }
  EXPECT_FALSE(fs::exists(dir / "bench"));  // refused before the folder is made
}

// --- infeasible on its face ----------------------------------------------------------------------------

TEST_F(Hostile, CheckSaysWhyNoPlanCanExist) {
  const Result r = run({"check", test_data("regressions/memetic-time-limit-infeasible-30.json").string(), "--distances",
                        "euclidean"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("infeasible on its face: no plan can serve every task\n    - total demand 196.56 kg exceeds what "
                       "the whole fleet can carry, 175 kg"),
            std::string::npos)
      << r.out;
  const Result valid = run({"check", kValid, "--distances", "euclidean"});
  EXPECT_EQ(valid.out.find("infeasible on its face"), std::string::npos) << valid.out;
}

// Every method, on a task no vehicle can reach (walled in by no-fly discs) and on a fleet that cannot carry
// the demand: an infeasible plan naming the cause, exit 1, at once (the memetic used to search until its
// limit, or for ever; ega, ga, kmeans and random stopped with exit 3 "no ground path").
TEST_F(Hostile, EveryMethodWritesAnInfeasiblePlanNamingWhyAtOnce) {
  const std::string regression = test_data("regressions/memetic-time-limit-infeasible-30.json").string();
  for (const std::string method : {"constructive", "exact", "milp", "random", "kmeans", "ga", "ega", "memetic"}) {
    for (const auto& [scenario, cause] : {std::pair{scenario_fixture("ValidEnclosedTask").string(), std::string("task T1")},
                                          std::pair{regression, std::string("total demand 196.56 kg")}}) {
      const fs::path out = dir / (method + ".plan.json");
      const Result r = run({"solve", scenario, "--allocation", method, "--out", out.string()}, 30);
      ASSERT_EQ(r.exit_code, 1) << method << " on " << scenario << ": " << r.err;
      const std::string plan = slurp(out);
      EXPECT_NE(plan.find("\"status\": \"infeasible\""), std::string::npos) << method << ": " << plan.substr(0, 500);
      EXPECT_NE(plan.find(cause), std::string::npos) << method << ": " << plan.substr(0, 500);
      fs::remove(out);
    }
  }
}

}  // namespace
}  // namespace rescueplan
