// The events file: what it accepts, what it refuses (naming the entry and the field), and the timeline.

#include <gtest/gtest.h>

#include "formulation/input_error.h"
#include "replanning_inputs.h"

namespace rescueplan::replanning {
namespace {

using testing::events;
using testing::mission15;

void expect_refused(const std::string& json, const std::string& named) {
  try {
    events(json);
    ADD_FAILURE() << "accepted: " << json;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("events.json: ", 0), 0u) << e.what();
  }
}

TEST(Events, ReadsEveryTypeAndWritesThemBack) {
  const std::string json = R"([
    {"time": 0, "type": "cancel_task", "task": "T3"},
    {"time": 100, "type": "new_task", "task": {"id": "N1", "position": [1000, 1000], "demand": 1, "service_time": 30, "priority": 9, "deadline": 2000}},
    {"time": 100, "type": "obstacle", "obstacle": {"center": [3000, -3000], "radius": 200, "blocks": "ground"}},
    {"time": 250.5, "type": "speed_factor", "vehicle": "ugv-1", "factor": 0.5},
    {"time": 300, "type": "vehicle_lost", "vehicle": "uav-2"},
    {"time": 400, "type": "cancel_task", "task": "N1"}
  ])";
  const MissionEvents e = events(json);
  ASSERT_EQ(e.size(), 6u);
  EXPECT_EQ(e[1].task.id, "N1");
  EXPECT_DOUBLE_EQ(e[1].task.service_time_s, 30.0);
  EXPECT_DOUBLE_EQ(e[1].task.deadline_s, 2000.0);
  EXPECT_EQ(e[2].obstacle.blocks, Blocks::ground);
  EXPECT_DOUBLE_EQ(e[3].factor, 0.5);
  EXPECT_EQ(e[4].vehicle, "uav-2");
  const MissionEvents again = events(events_to_json(e));
  EXPECT_EQ(events_to_json(again), events_to_json(e));

  const EventTimeline tl = timeline_of(mission15(), e);
  ASSERT_EQ(tl.tasks.size(), mission15().num_tasks() + 1);
  EXPECT_EQ(tl.tasks.back().id, "N1");
  EXPECT_DOUBLE_EQ(tl.released_s.back(), 100.0);
  EXPECT_DOUBLE_EQ(*tl.cancelled_s.back(), 400.0);
  EXPECT_DOUBLE_EQ(*tl.cancelled_s[2], 0.0);
  EXPECT_EQ(tl.obstacles.size(), mission15().obstacles().size() + 1);
  EXPECT_DOUBLE_EQ(tl.obstacle_from_s.back(), 100.0);
  const std::size_t ugv1 = *mission15().vehicle_index("ugv-1");
  EXPECT_DOUBLE_EQ(tl.factor_at(ugv1, 250.0), 1.0);
  EXPECT_DOUBLE_EQ(tl.factor_at(ugv1, 251.0), 0.5);
  EXPECT_DOUBLE_EQ(*tl.lost_s[*mission15().vehicle_index("uav-2")], 300.0);
  EXPECT_EQ(with_all_tasks(mission15(), tl).num_tasks(), tl.tasks.size());
}

TEST(Events, RefusesMalformedEntriesNamingTheEntryAndTheField) {
  expect_refused(R"({"time": 1})", "(top level): expected an array of events");
  expect_refused(R"([{"time": 1, "type": "earthquake"}])", "events[0].type: unknown event type \"earthquake\"");
  expect_refused(R"([{"type": "cancel_task", "task": "T1"}])", "events[0].time: required field is missing");
  expect_refused(R"([{"time": -5, "type": "cancel_task", "task": "T1"}])", "events[0].time: must be >= 0");
  expect_refused(R"([{"time": 10, "type": "cancel_task", "task": "T1"}, {"time": 5, "type": "cancel_task", "task": "T2"}])",
                 "events[1].time: 5 s is earlier than the event before (10 s)");
  expect_refused(R"([{"time": 1, "type": "cancel_task", "task": "T99"}])", "events[0].task: no task \"T99\"");
  expect_refused(R"([{"time": 1, "type": "cancel_task", "task": "T1"}, {"time": 2, "type": "cancel_task", "task": "T1"}])",
                 "events[1].task: already cancelled: \"T1\"");
  expect_refused(R"([{"time": 1, "type": "vehicle_lost", "vehicle": "uav-9"}])", "events[0].vehicle: no vehicle \"uav-9\"");
  expect_refused(R"([{"time": 1, "type": "vehicle_lost", "vehicle": "uav-1"}, {"time": 2, "type": "speed_factor", "vehicle": "uav-1", "factor": 0.5}])",
                 "events[1].vehicle: \"uav-1\" is already lost");
  expect_refused(R"([{"time": 1, "type": "speed_factor", "vehicle": "uav-1", "factor": 0}])", "events[0].factor: must be in (0, 1]");
  expect_refused(R"([{"time": 1, "type": "speed_factor", "vehicle": "uav-1", "factor": 1.5}])", "events[0].factor: must be in (0, 1]");
  expect_refused(R"([{"time": 1, "type": "new_task", "task": {"id": "T1", "position": [10, 10]}}])", "events[0].task.id: duplicate task id \"T1\"");
  // Inside obstacle 1 of the scenario (centre (2734.2, 1308.6), radius 599, safety 50 m).
  expect_refused(R"([{"time": 1, "type": "new_task", "task": {"id": "N", "position": [2734, 1308]}}])",
                 "events[0].task.position: inside obstacle 1");
  // Inside an obstacle that appeared before it.
  expect_refused(R"([{"time": 1, "type": "obstacle", "obstacle": {"center": [100, 3000], "radius": 300}},
                     {"time": 2, "type": "new_task", "task": {"id": "N", "position": [100, 3100]}}])",
                 "events[1].task.position: inside obstacle 5");
  expect_refused(R"([{"time": 1, "type": "new_task", "task": {"id": "N", "position": [1e6, 0]}}])", "events[0].task.position: (1e+06, 0) is outside bounds");
  expect_refused(R"([{"time": 1, "type": "new_task", "task": {"id": "N", "position": [10, 10], "priority": -1}}])", "events[0].task.priority");
  expect_refused(R"([{"time": 1, "type": "obstacle", "obstacle": {"center": [100, 100], "radius": -3}}])", "events[0].obstacle.radius");
  expect_refused(R"([{"time": 1, "type": "obstacle", "obstacle": {"center": [10, 10], "radius": 100}}])", "events[0].obstacle: covers the base");
  expect_refused(R"([{"time": 1, "type": "new_task"}])", "events[0].task: required field is missing");
  expect_refused(R"([{"time": 600, "type": "new_task", "task": {"id": "N", "position": [10, 10], "deadline": 300}}])",
                 "events[0].task.deadline: 300 s is before the event's time, 600 s");
  expect_refused(R"([{"time": 1, "type": "new_task", "task": {"id": "N", "position": [10, 10], "release": -2}}])",
                 "events[0].task.release: must be >= 0");
  expect_refused(R"([{"time": 1, "type": "cancel_task", "task": "T1", "time": 2}])", "duplicate");
}

// The benchmark's fixture (docs/BENCHMARKS.md, replanning on mission-60) stays readable.
TEST(Events, TheMission60FixtureReads) {
  const Instance scenario = read_scenario(testing::data_path("replanning/mission-60.json"));
  const MissionEvents e = read_events(testing::data_path("replanning/mission-60.events.json"), scenario);
  ASSERT_EQ(e.size(), 6u);
  EXPECT_EQ(e[3].type, EventType::obstacle);
  EXPECT_EQ(e[5].task.id, "N2");
}

// A new task may reuse no id, not even a cancelled one: plans would then name two tasks alike.
TEST(Events, KeepsACancelledIdTaken) {
  expect_refused(R"([{"time": 1, "type": "cancel_task", "task": "T1"},
                     {"time": 2, "type": "new_task", "task": {"id": "T1", "position": [10, 10]}}])",
                 "events[1].task.id: duplicate task id \"T1\"");
}

}  // namespace
}  // namespace rescueplan::replanning
