// What one replan costs in the process (docs/BENCHMARKS.md, "Replanning"): a memetic plan of mission-60 at 0
// (latency), one new critical casualty at 600 s, replanned by greedy insertion and by the memetic with a 0.1 s
// budget, the validated plan built (not written). Also the geometry a replan rebuilds: the visibility
// graphs of the map with one more obstacle, against those of the map as it was. And the same two replans
// through the command line, the whole process timed from its spawn to its exit (the issue's targets: 20 ms
// and 200 ms with the validated plan written).

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "formulation/geometry_profiles.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "pipeline/solve.h"
#include "replanning/replan.h"

namespace {

using namespace rescueplan;

const Instance& mission60() {
  static const Instance instance = read_scenario(std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/mission-60.json");
  return instance;
}

// Read, not solved: a memetic plan of mission-60 stopped by an iteration count took over 15 minutes to make,
// and one stopped by the clock is not reproducible. The file is `rescueplan solve data/scenarios/mission-60.json
// --allocation memetic --objective latency --time-limit 5 --smooth none`, written once.
const Plan& plan_at_zero() {
  static const Plan plan = read_plan(std::string(RESCUEPLAN_PROJECT_DIR) + "/bench/replanning/mission-60-latency.plan.json");
  return plan;
}

const MissionEvents& one_new_task() {
  static const MissionEvents events = parse_events(
      R"([{"time": 600, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 2.0, "priority": 9, "deadline": 2400}}])",
      "events", mission60());
  return events;
}

void replan_with(benchmark::State& state, pipeline::Allocation allocation) {
  pipeline::SolveOptions o;
  o.allocation = allocation;
  o.objective = Objective::latency;
  o.time_limit_s = allocation == pipeline::Allocation::memetic ? 0.1 : 0.0;
  o.memetic.time_limit_s = o.time_limit_s;
  const Plan& plan = plan_at_zero();
  bool valid = true;
  for (auto _ : state) {
    const replanning::Replanned r = replanning::replan(mission60(), one_new_task(), plan, 600.0, o);
    valid = valid && r.report.valid();
    benchmark::DoNotOptimize(r.plan.summary);
  }
  state.counters["valid"] = valid ? 1 : 0;
}

void BM_ReplanConstructive(benchmark::State& state) { replan_with(state, pipeline::Allocation::constructive); }
void BM_ReplanMemetic100ms(benchmark::State& state) { replan_with(state, pipeline::Allocation::memetic); }

void BM_GeometryOfTheMap(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(GeometryProfiles(mission60()));
}

void BM_GeometryWithOneMoreObstacle(benchmark::State& state) {
  Instance::Data d = mission60().data();
  d.tasks.clear();
  d.obstacles.push_back({{276.1, -3673.7}, 300.0, Blocks::all});
  const Instance map(std::move(d));
  for (auto _ : state) benchmark::DoNotOptimize(GeometryProfiles(map));
}

// `rescueplan replan` as a user runs it: start, read the scenario, the plan and the events, replan,
// validate, write the plan atomically, exit. Wall time per process; output to /dev/null.
void replan_command(benchmark::State& state, const std::vector<std::string>& method) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path() / "rescueplan-replan-bench";
  fs::create_directories(folder);
  const fs::path events = folder / "one.json";
  std::ofstream(events) << R"([{"time": 600, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 2.0, "priority": 9, "deadline": 2400}}])";
  const std::string project = RESCUEPLAN_PROJECT_DIR;
  std::vector<std::string> args{RESCUEPLAN_BINARY, "replan", project + "/data/scenarios/mission-60.json",
                                project + "/bench/replanning/mission-60-latency.plan.json", "--at", "600",
                                "--events", events.string(), "--objective", "latency", "--out",
                                (folder / "new.json").string()};
  args.insert(args.end(), method.begin(), method.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
  bool ok = true;
  for (auto _ : state) {
    pid_t child = 0;
    int status = 0;
    ok = ok && posix_spawn(&child, argv[0], &quiet, nullptr, argv.data(), environ) == 0 &&
         waitpid(child, &status, 0) == child && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  posix_spawn_file_actions_destroy(&quiet);
  if (!ok) state.SkipWithError("rescueplan replan failed");
  fs::remove_all(folder);
}

void BM_ReplanCommandConstructive(benchmark::State& state) { replan_command(state, {"--allocation", "constructive"}); }
void BM_ReplanCommandMemetic100ms(benchmark::State& state) {
  replan_command(state, {"--allocation", "memetic", "--time-limit", "0.1"});
}

BENCHMARK(BM_ReplanConstructive)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReplanMemetic100ms)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeometryOfTheMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeometryWithOneMoreObstacle)->Unit(benchmark::kMillisecond);
// The child's time, not this process's CPU: wall time.
BENCHMARK(BM_ReplanCommandConstructive)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReplanCommandMemetic100ms)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
