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

// A plan replanned under events names their new tasks: the scenario alone does not know them, so `view`
// refuses it as before; with --events it reads it as `validate --events` does and draws the new tasks.
TEST_F(ViewCommand, AReplannedPlanIsShownWithItsEvents) {
  const std::string scenario = test_data("mission/mission-15.json").string();
  const std::string plan = test_data("replanning/mission-15-lost-ugv.plan.json").string();
  const std::string events = test_data("replanning/mission-15-lost-ugv.events.json").string();
  const fs::path out = dir / "mission.html";
  const Result refused = rescueplan({"view", scenario, plan, "--out", out.string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("no task \"new-3\""), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out));

  const Result shown = rescueplan({"view", scenario, plan, "--events", events, "--out", out.string()});
  EXPECT_EQ(shown.exit_code, 0) << shown.err;
  const std::string page = slurp(out);
  EXPECT_NE(page.find("\"id\":\"new-3\""), std::string::npos);
  EXPECT_NE(page.find("\"known_from\":233.368"), std::string::npos) << "the new task, with when it became known";
  EXPECT_NE(page.find("\"from\":393.012"), std::string::npos) << "the collapse, with when it appeared";
}

TEST_F(ViewCommand, MalformedEventsAreBadInputAndNothingWritten) {
  const fs::path events = dir / "events.json", out = dir / "mission.html";
  std::ofstream(events) << R"([{"time": 10, "type": "earthquake"}])";
  const Result r = rescueplan({"view", test_data("mission/mission-15.json").string(),
                               test_data("replanning/mission-15-lost-ugv.plan.json").string(), "--events", events.string(),
                               "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("events[0].type"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace rescueplan::app_testing
