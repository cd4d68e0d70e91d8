// The solver modules (core/solver_module.h): the executable loads rescueplan-NAME.so from its own folder
// when a command first needs it. A copy of the executable alone runs what needs no solver library, and says
// which module it cannot load, with nothing written, where a command needs one.

#include <gtest/gtest.h>

#include "command_fixture.h"

namespace rescueplan::app_testing {
namespace {

class SolverModules : public Command {
 protected:
  // The executable copied into a folder of its own in the build tree (where programs may run, which a
  // temporary folder need not allow), with the given modules beside it and no others.
  std::string alone_with(const std::vector<std::string>& modules) {
    const fs::path built = RESCUEPLAN_BINARY;
    folder = built.parent_path().parent_path() / "solver-modules-test" / dir.filename();
    fs::create_directories(folder);
    fs::copy_file(built, folder / "rescueplan", fs::copy_options::overwrite_existing);
    for (const std::string& m : modules)
      fs::copy_file(built.parent_path() / ("rescueplan-" + m + ".so"), folder / ("rescueplan-" + m + ".so"),
                    fs::copy_options::overwrite_existing);
    return (folder / "rescueplan").string();
  }
  void TearDown() override {
    if (!folder.empty()) fs::remove_all(folder);
    Command::TearDown();
  }
  fs::path folder;
  const std::string scenario = scenario_fixture("Valid").string();
};

TEST_F(SolverModules, WhatNeedsNoSolverLibraryRunsWithoutAnyModule) {
  const std::string binary = alone_with({});
  const Result check = run(binary, {"check", scenario});
  EXPECT_EQ(check.exit_code, 0) << check.err;
  const Result distances = run(binary, {"distances", scenario, "--kind", "ground"});
  EXPECT_EQ(distances.exit_code, 0) << distances.err;
  // A plan from the whole build (solve's certificate runs the LP bounds of the exact module).
  const std::string plan = (dir / "plan.json").string();
  const Result solve = rescueplan({"solve", scenario, "--allocation", "constructive", "--smooth", "none", "--out", plan});
  ASSERT_EQ(solve.exit_code, 0) << solve.err;
  const Result validate = run(binary, {"validate", scenario, plan});
  EXPECT_EQ(validate.exit_code, 0) << validate.out << validate.err;
  const std::string events = (dir / "events.json").string();
  std::ofstream(events) << R"([{"time": 10, "type": "new_task", "task": {"id": "N1", "position": [20, 20], "demand": 0.5}}])";
  const std::string replanned = (dir / "new.json").string();
  const Result replan = run(binary, {"replan", scenario, plan, "--at", "10", "--events", events, "--allocation",
                                     "constructive", "--out", replanned});
  EXPECT_EQ(replan.exit_code, 0) << replan.err;
  const Result valid = run(binary, {"validate", scenario, replanned, "--events", events});
  EXPECT_EQ(valid.exit_code, 0) << valid.out << valid.err;
}

TEST_F(SolverModules, AMissingModuleIsNamedAndNothingIsWritten) {
  const std::string binary = alone_with({});
  const std::string plan = (dir / "plan.json").string();
  const Result r = run(binary, {"solve", scenario, "--allocation", "milp", "--smooth", "none", "--out", plan});
  EXPECT_EQ(r.exit_code, 3);  // an installation fault, not bad input
  EXPECT_NE(r.err.find("cannot load the exact module (CBC, CLP and Ipopt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((folder / "rescueplan-exact.so").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(plan));
  const std::string given = (dir / "given.json").string();
  ASSERT_EQ(rescueplan({"solve", scenario, "--allocation", "constructive", "--smooth", "none", "--out", given}).exit_code, 0);
  const Result smoothed = run(binary, {"smooth", scenario, given, "--out", plan});
  EXPECT_EQ(smoothed.exit_code, 3);
  EXPECT_NE(smoothed.err.find("the ceres module (Ceres"), std::string::npos) << smoothed.err;
  EXPECT_FALSE(fs::exists(plan));
}

TEST_F(SolverModules, TheModuleBesideTheCopyIsTheOneLoaded) {
  const std::string binary = alone_with({"exact"});
  const std::string plan = (dir / "plan.json").string();
  const Result r = run(binary, {"solve", scenario, "--allocation", "milp", "--smooth", "none", "--out", plan});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(plan));
}

// Each module resolves every symbol it needs from the executable (loaded with RTLD_NOW) and runs.
TEST_F(SolverModules, EveryModuleLoadsAndRuns) {
  const std::string plan = (dir / "plan.json").string();
  const auto ok = [&](const std::vector<std::string>& args) {
    const Result r = rescueplan(args);
    EXPECT_EQ(r.exit_code, 0) << args[0] << " " << args.back() << ": " << r.err;
  };
  ok({"solve", scenario, "--allocation", "milp", "--paths", "rrt", "--picture", (dir / "map.png").string(),
      "--timeline-picture", (dir / "timeline.png").string(), "--out", plan});  // exact, rrt, ceres, pictures
  EXPECT_TRUE(fs::exists(dir / "map.png"));
  EXPECT_TRUE(fs::exists(dir / "timeline.png"));
  ok({"smooth", scenario, plan, "--cross-check", "--out", (dir / "smoothed.json").string()});  // ipopt
  ok({"import", "kml", test_data("interchange/golden/lisbon.kml").string(), "--out",
      (dir / "imported.json").string()});  // geodata
}

}  // namespace
}  // namespace rescueplan::app_testing
