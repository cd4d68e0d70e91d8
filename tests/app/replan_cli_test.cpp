// `rescueplan replan`, `simulate`, `bench replan` and `validate --events` as a user runs them: exit codes,
// messages naming the entry and the field, and nothing written on bad input.

#include <gtest/gtest.h>

#include "command_fixture.h"

namespace rescueplan::app_testing {
namespace {

class ReplanCommand : public Command {
 protected:
  const std::string scenario = test_data("mission/mission-15.json").string();
  std::string plan() {
    const std::string path = (dir / "plan.json").string();
    if (!fs::exists(path)) {
      const Result r = rescueplan({"solve", scenario, "--allocation", "memetic", "--objective", "latency", "--memetic-iterations",
                                   "300", "--smooth", "none", "--out", path});
      EXPECT_EQ(r.exit_code, 0) << r.err;
    }
    return path;
  }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
};

const char* const two_events = R"([
  {"time": 300, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 1, "priority": 9}},
  {"time": 600, "type": "vehicle_lost", "vehicle": "uav-1"}
])";

TEST_F(ReplanCommand, WritesAValidPlanThatValidateWithEventsAccepts) {
  const std::string events = write("events.json", two_events);
  const std::string out = (dir / "new.json").string();
  const Result r = rescueplan({"replan", scenario, plan(), "--at", "600", "--events", events, "--allocation", "memetic",
                               "--memetic-iterations", "300", "--objective", "latency", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("replanned at 600 s"), std::string::npos) << r.out;
  const Result v = rescueplan({"validate", scenario, out, "--events", events});
  EXPECT_EQ(v.exit_code, 0) << v.out;
  // Without the events the new task is unknown to the scenario: the plain validator refuses the plan.
  EXPECT_EQ(rescueplan({"validate", scenario, out}).exit_code, 1);
  // The first plan, flown on as it was, breaks the events: the lost UAV goes on and N1 is never served.
  const Result old = rescueplan({"validate", scenario, plan(), "--events", events});
  EXPECT_EQ(old.exit_code, 1);
  EXPECT_NE(old.out.find("moves-after-loss uav-1"), std::string::npos) << old.out;
  EXPECT_NE(old.out.find("task-missing N1"), std::string::npos) << old.out;
}

TEST_F(ReplanCommand, WarnsAboutEventsAfterItsTime) {
  const std::string events = write("events.json", two_events);
  const Result r = rescueplan({"replan", scenario, plan(), "--at", "100", "--events", events, "--allocation", "constructive",
                               "--out", (dir / "new.json").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("2 event(s) after 100 s are not known yet"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("the plan as it was still holds"), std::string::npos) << r.out;
}

TEST_F(ReplanCommand, RefusesBadInputWithExit2AndWritesNothing) {
  const std::string p = plan();
  const std::string out = (dir / "new.json").string();
  const auto refused = [&](const std::vector<std::string>& args, const std::string& named) {
    const Result r = rescueplan(args);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  };
  const std::string bad_type = write("bad-type.json", R"([{"time": 1, "type": "meteor"}])");
  refused({"replan", scenario, p, "--at", "10", "--events", bad_type, "--out", out}, "bad-type.json: events[0].type: unknown event type");
  const std::string bad_task = write("bad-task.json", R"([{"time": 1, "type": "cancel_task", "task": "T1"}, {"time": 0.5, "type": "cancel_task", "task": "T2"}])");
  refused({"replan", scenario, p, "--at", "10", "--events", bad_task, "--out", out}, "events[1].time: 0.5 s is earlier");
  refused({"replan", scenario, p, "--at", "-4", "--out", out}, "--at: must be a time between 0");
  refused({"replan", scenario, p, "--at", "nan", "--out", out}, "--at");
  refused({"replan", scenario, (dir / "missing.json").string(), "--at", "10", "--out", out}, "missing.json");
  refused({"validate", scenario, p, "--events", bad_type}, "events[0].type");
  refused({"simulate", scenario, "--events", bad_type, "--out", (dir / "run").string()}, "events[0].type");
  EXPECT_FALSE(fs::exists(dir / "run" / "executed.plan.json"));
}

TEST_F(ReplanCommand, SimulateWritesTheRunAndItsExecutedMissionIsValid) {
  const std::string events = write("events.json", two_events);
  const fs::path run = dir / "run";
  const Result r = rescueplan({"simulate", scenario, "--events", events, "--allocation", "memetic", "--memetic-iterations", "300",
                               "--objective", "latency", "--smooth", "none", "--out", run.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("executed mission valid under the events"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no replanning"), std::string::npos);
  EXPECT_NE(r.out.find("offline"), std::string::npos);
  for (const char* f : {"plan-0.json", "plan-1.json", "plan-2.json", "executed.plan.json", "log.csv"}) EXPECT_TRUE(fs::exists(run / f)) << f;
  const std::string log = slurp(run / "log.csv");
  EXPECT_EQ(log.rfind("step,time_s,events,replan_wall_s,kept,", 0), 0u) << log;
  EXPECT_NE(log.find("\n2,600,vehicle_lost,"), std::string::npos) << log;
  EXPECT_EQ(rescueplan({"validate", scenario, (run / "executed.plan.json").string(), "--events", events}).exit_code, 0);
}

}  // namespace
}  // namespace rescueplan::app_testing
