// The `rescueplan` command run as a subprocess: exit codes, messages on stderr, and the files it leaves.
// Exit codes: 0 done, 2 bad input (refused scenario, bad option, unknown subcommand).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/scenario_io.h"
#include "formulation/travel_matrices.h"
#include "tests/app/command_fixture.h"
#include "tests/scenario_refusals.h"

namespace rescueplan {
namespace {

using namespace app_testing;

// --- check ---------------------------------------------------------------------------------------------

class CheckRefusal : public Command, public ::testing::WithParamInterface<testing::ScenarioRefusal> {};

TEST_P(CheckRefusal, ExitsTwoWithFileFieldAndProblemOnStderr) {
  const testing::ScenarioRefusal& r = GetParam();
  const fs::path path = scenario_fixture(std::string(r.fixture));
  const Result run = rescueplan({"check", path.string(), "--distances", "euclidean"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const std::string expected = path.string() + ": " + std::string(r.field) + ": ";
  EXPECT_NE(run.err.find(expected), std::string::npos) << "stderr: " << run.err << "\nexpected: " << expected;
  EXPECT_NE(run.err.find(r.problem), std::string::npos) << "stderr: " << run.err << "\nexpected: " << r.problem;
  EXPECT_EQ(run.out, "");
}

INSTANTIATE_TEST_SUITE_P(Fixtures, CheckRefusal, ::testing::ValuesIn(testing::scenario_refusals),
                         [](const ::testing::TestParamInfo<testing::ScenarioRefusal>& info) {
                           return std::string(info.param.fixture);
                         });

using CheckCommand = Command;

TEST_F(CheckCommand, ValidScenarioWithStraightLineDistancesExitsZero) {
  const Result run = rescueplan({"check", scenario_fixture("Valid").string(), "--distances", "euclidean"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("scenario valid"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("tasks      3, total demand 15 kg"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("obstacles  2 (1 block all, 1 block ground only)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("constructive assignment: serves every task"), std::string::npos) << run.out;
  EXPECT_EQ(run.err, "");
}

TEST_F(CheckCommand, ValidScenarioWithGeodesicDistancesExitsZero) {
  const Result run = rescueplan({"check", scenario_fixture("Valid").string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("constructive assignment: serves every task"), std::string::npos) << run.out;
}

TEST_F(CheckCommand, ObstacleFreeScenarioWithDefaultDistancesExitsZero) {
  const Result run = rescueplan({"check", scenario_fixture("ValidWithoutObstacles").string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("geodesic round trip"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("constructive assignment: serves every task"), std::string::npos) << run.out;
}

TEST_F(CheckCommand, BenchmarkFileExitsZeroAndSaysItsDistances) {
  const fs::path vrp = test_data("benchmarks/cvrp/P-n16-k8.vrp");
  const Result run = rescueplan({"check", vrp.string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("distances  fixed by the file (rounded)"), std::string::npos) << run.out;
}

TEST_F(CheckCommand, BadBenchmarkFileExitsTwoNamingFileAndField) {
  const fs::path bad = test_data("benchmarks/MissingDimension.vrp");
  const Result run = rescueplan({"check", bad.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(bad.string() + ": DIMENSION: required field is missing"), std::string::npos) << run.err;
}

TEST_F(CheckCommand, MissingFileExitsTwoNamingThePath) {
  const fs::path missing = dir / "nothing.json";
  const Result run = rescueplan({"check", missing.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(missing.string() + ": cannot open for reading"), std::string::npos) << run.err;
}

TEST_F(CheckCommand, UnknownDistancesValueExitsTwo) {
  const Result run = rescueplan({"check", scenario_fixture("Valid").string(), "--distances", "manhattan"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("manhattan"), std::string::npos) << run.err;
}

TEST_F(CheckCommand, MissingScenarioArgumentExitsTwo) {
  EXPECT_EQ(rescueplan({"check"}).exit_code, 2);
}

// --- generate ------------------------------------------------------------------------------------------

using GenerateCommand = Command;

TEST_F(GenerateCommand, ObstacleFreeScenarioIsWrittenAndLoadsBack) {
  const fs::path out = dir / "scenario.json";
  const Result run = rescueplan({"generate", "--tasks", "6", "--uavs", "3", "--ugvs", "2", "--obstacles", "0",
                              "--seed", "4", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(files_in_dir(), std::vector<std::string>{"scenario.json"});
  const Instance s = read_scenario(out);
  EXPECT_EQ(s.name(), "generated-6-s4");
  EXPECT_EQ(s.num_tasks(), 6u);
  EXPECT_EQ(s.vehicles().size(), 5u);
}

TEST_F(GenerateCommand, SameOptionsGiveTheSameBytesOnFileAndStdout) {
  const std::vector<std::string> opts{"generate", "--tasks", "5", "--uavs", "2", "--ugvs", "1", "--obstacles", "0",
                                      "--seed", "9"};
  std::vector<std::string> to_file = opts;
  to_file.insert(to_file.end(), {"--out", (dir / "a.json").string()});
  ASSERT_EQ(rescueplan(to_file).exit_code, 0);
  const Result to_stdout = rescueplan(opts);
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, slurp(dir / "a.json"));
  EXPECT_EQ(rescueplan(opts).out, to_stdout.out);
}

TEST_F(GenerateCommand, DefaultSetupWithObstaclesExitsZero) {
  const fs::path out = dir / "paper.json";
  const Result run = rescueplan({"generate", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Instance s = read_scenario(out);
  EXPECT_EQ(s.num_tasks(), 15u);
  EXPECT_EQ(s.obstacles().size(), 5u);
}

struct BadGenerateOptions {
  const char* name;
  std::vector<std::string> args;
  const char* message;  // a substring of stderr
};
void PrintTo(const BadGenerateOptions& b, std::ostream* os) { *os << b.name; }

class GenerateRefusal : public Command, public ::testing::WithParamInterface<BadGenerateOptions> {};

TEST_P(GenerateRefusal, ExitsTwoAndLeavesNoFileNorTemporary) {
  std::vector<std::string> args{"generate"};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  args.insert(args.end(), {"--out", (dir / "x.json").string()});
  const Result run = rescueplan(args);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find(GetParam().message), std::string::npos) << run.err;
  EXPECT_EQ(files_in_dir(), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(
    Options, GenerateRefusal,
    ::testing::Values(
        BadGenerateOptions{"NegativeTasks", {"--tasks", "-1", "--obstacles", "0"}, "--tasks must be >= 0"},
        BadGenerateOptions{"TooManyTasks", {"--tasks", "5001", "--obstacles", "0"}, "--tasks must be at most 5000"},
        BadGenerateOptions{"EmptyFleet", {"--uavs", "0", "--ugvs", "0", "--obstacles", "0"}, "the fleet is empty"},
        BadGenerateOptions{"NegativeUavs", {"--uavs", "-2", "--obstacles", "0"}, "--uavs and --ugvs must be >= 0"},
        BadGenerateOptions{"TooManyObstacles", {"--obstacles", "201"}, "--obstacles must be at most 200"},
        BadGenerateOptions{"NotANumber", {"--tasks", "many"}, "--tasks"},
        BadGenerateOptions{"UnknownOption", {"--colour", "red"}, "--colour"},
        BadGenerateOptions{"FleetCannotServeHeavyTasks", {"--tasks", "5", "--uavs", "2", "--ugvs", "0", "--obstacles", "0"},
                           "--ugvs"},
        BadGenerateOptions{"FleetTooSmall", {"--tasks", "40", "--uavs", "0", "--ugvs", "1", "--obstacles", "0"},
                           "no feasible scenario"}),
    [](const ::testing::TestParamInfo<BadGenerateOptions>& info) { return std::string(info.param.name); });

TEST_F(GenerateCommand, UnwritableOutputExitsTwoAndLeavesNothing) {
  const fs::path out = dir / "missing-folder" / "x.json";
  const Result run = rescueplan({"generate", "--tasks", "3", "--obstacles", "0", "--out", out.string()});
  EXPECT_EQ(run.exit_code, 2);  // a bad output argument is bad input
  EXPECT_NE(run.err.find(out.string()), std::string::npos) << run.err;
  EXPECT_EQ(files_in_dir(), std::vector<std::string>{});
}

// --- the command line itself ---------------------------------------------------------------------------

using CommandLine = Command;

TEST_F(CommandLine, UnknownSubcommandExitsTwo) {
  const Result run = rescueplan({"frobnicate"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("subcommand is required"), std::string::npos) << run.err;  // CLI11's wording
}

TEST_F(CommandLine, NoSubcommandExitsTwo) { EXPECT_EQ(rescueplan({}).exit_code, 2); }

TEST_F(CommandLine, UnknownTopLevelOptionExitsTwo) { EXPECT_EQ(rescueplan({"--verbose-please"}).exit_code, 2); }

TEST_F(CommandLine, HelpExitsZeroAndListsSubcommands) {
  const Result run = rescueplan({"--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("generate"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("check"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace rescueplan
