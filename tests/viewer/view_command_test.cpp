// `rescueplan view` as a subprocess: exit codes, messages naming file and field, no partial output.

#include <gtest/gtest.h>

#include "command_fixture.h"

namespace rescueplan::app_testing {
namespace {

class ViewCommand : public Command {
 protected:
  static std::string viewer_data(const std::string& name) { return test_data("viewer/" + name).string(); }
};

TEST_F(ViewCommand, WritesOnePageAndSaysWhere) {
  const fs::path out = dir / "mission.html";
  const Result r = rescueplan({"view", viewer_data("mission.json"), viewer_data("plan-speed.json"), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mission page written to " + out.string()), std::string::npos) << r.out;
  EXPECT_TRUE(slurp(out).starts_with("<!DOCTYPE html>"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1) << "no temporary file left";
}

TEST_F(ViewCommand, SameInputsGiveTheSameBytes) {
  const fs::path a = dir / "a.html", b = dir / "b.html";
  ASSERT_EQ(rescueplan({"view", viewer_data("mission.json"), viewer_data("plan-times.json"), "--out", a.string()}).exit_code, 0);
  ASSERT_EQ(rescueplan({"view", viewer_data("mission.json"), viewer_data("plan-times.json"), "--out", b.string()}).exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
}

TEST_F(ViewCommand, APlanOfAnotherScenarioIsRefusedAndNothingWritten) {
  const fs::path out = dir / "mission.html";
  const Result r = rescueplan({"view", test_data("mission/mission-15.json").string(), viewer_data("plan-speed.json"),
                               "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(viewer_data("plan-speed.json") + ": scenario: the plan is for scenario \"viewer-mission\""),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ViewCommand, AnUnknownVehicleIsRefusedNamingTheField) {
  std::string plan = slurp(viewer_data("plan-speed.json"));
  plan.replace(plan.find("\"uav-2\""), 7, "\"uav-7\"");
  const fs::path plan_file = dir / "plan.json", out = dir / "mission.html";
  std::ofstream(plan_file) << plan;
  const Result r = rescueplan({"view", viewer_data("mission.json"), plan_file.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(plan_file.string() + ": routes[1].vehicle: no vehicle \"uav-7\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ViewCommand, AnUnreadablePlanOrMissingOutIsBadInput) {
  const fs::path out = dir / "mission.html";
  const Result missing = rescueplan({"view", viewer_data("mission.json"), (dir / "none.json").string(), "--out", out.string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.json"), std::string::npos) << missing.err;
  const Result no_out = rescueplan({"view", viewer_data("mission.json"), viewer_data("plan-speed.json")});
  EXPECT_EQ(no_out.exit_code, 2);
  const Result into_input = rescueplan({"view", viewer_data("mission.json"), viewer_data("plan-speed.json"), "--out",
                                        viewer_data("plan-speed.json")});
  EXPECT_EQ(into_input.exit_code, 2);
  EXPECT_NE(into_input.err.find("refusing to overwrite an input"), std::string::npos) << into_input.err;
  const Result empty_out = rescueplan({"view", viewer_data("mission.json"), viewer_data("plan-speed.json"), "--out", ""});
  EXPECT_EQ(empty_out.exit_code, 2);
  const Result folder_out = rescueplan({"view", viewer_data("mission.json"), viewer_data("plan-speed.json"), "--out", dir.string()});
  EXPECT_EQ(folder_out.exit_code, 2);
  EXPECT_NE(folder_out.err.find("is a folder"), std::string::npos) << folder_out.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace rescueplan::app_testing
