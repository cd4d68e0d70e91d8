// Offspring in batches (MemeticOptions::offspring_batch > 1): the plan depends on the seed and the batch,
// not on how many threads educate it; the offspring budget holds exactly; and the batch runner runs every
// job once, carrying a job's exception to the caller.

#include <atomic>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/assignment.h"
#include "heuristics/memetic/batch_runner.h"
#include "heuristics/memetic/memetic.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

MemeticOptions batched(Objective objective, int batch, int threads, std::int64_t offspring) {
  MemeticOptions o = testing::after_offspring(objective, offspring);
  o.offspring_batch = batch;
  o.threads = threads;
  return o;
}

void expect_same_run(const MemeticResult& a, const MemeticResult& b, const std::string& what) {
  EXPECT_EQ(a.result.assignment.routes, b.result.assignment.routes) << what;
  EXPECT_EQ(a.result.cost.makespan_s, b.result.cost.makespan_s) << what;
  EXPECT_EQ(a.result.cost.total_distance_m, b.result.cost.total_distance_m) << what;
  EXPECT_EQ(a.result.cost.weighted_latency_s, b.result.cost.weighted_latency_s) << what;
  EXPECT_EQ(a.iterations, b.iterations) << what;
  EXPECT_EQ(a.restarts, b.restarts) << what;
  ASSERT_EQ(a.curve.size(), b.curve.size()) << what;
  for (std::size_t k = 0; k < a.curve.size(); ++k) {
    EXPECT_EQ(a.curve[k].iteration, b.curve[k].iteration) << what;
    EXPECT_EQ(a.curve[k].total_distance_m, b.curve[k].total_distance_m) << what;
  }
}

TEST(OffspringBatch, TheThreadCountChangesNothingButTheTime) {
  const Instance inst = testing::small_instance(8, 40, 10, 5);
  const TravelMatrices tm = testing::euclidean(inst);
  for (Objective objective : {Objective::makespan, Objective::distance})
    for (int batch : {2, 3}) {
      std::optional<MemeticResult> first;
      for (int threads : {1, 2, 3}) {
        Rng rng(7);
        MemeticOptions o = batched(objective, batch, threads, 150);
        o.restart_after = 60;  // restarts inside the budget, with their random tours in the batches
        const MemeticResult r = run_memetic(inst, tm, o, rng);
        ASSERT_EQ(r.result.status, PlanStatus::feasible) << r.result.reason;
        EXPECT_TRUE(assignment_cost(inst, tm, r.result.assignment).feasible);
        EXPECT_EQ(r.iterations, 150);
        if (!first) first = r;
        else expect_same_run(*first, r, "batch " + std::to_string(batch) + ", " + std::to_string(threads) + " threads");
      }
      const MethodValue* recorded = find_method(first->result.method, "memetic.offspring_batch");
      ASSERT_NE(recorded, nullptr);
      EXPECT_EQ(std::get<std::int64_t>(*recorded), batch);
    }
}

TEST(OffspringBatch, TheThreadCountChangesNothingUnderTheMissionModel) {
  // Each thread scores routes on its own copy of the search data (the mission scorer and its cache are state);
  // whichever thread educates an offspring, its score is the same.
  const auto missions = testing::small_missions(3, 9, 6);
  EXPECT_EQ(missions.size(), 3u);
  for (const auto& [seed, inst] : missions) {
    const TravelMatrices tm = testing::euclidean(inst);
    Rng a(seed), b(seed);
    const MemeticResult ra = run_memetic(inst, tm, batched(Objective::latency, 2, 1, 80), a);
    const MemeticResult rb = run_memetic(inst, tm, batched(Objective::latency, 2, 2, 80), b);
    expect_same_run(ra, rb, "seed " + std::to_string(seed));
    EXPECT_EQ(a.next(), b.next());
  }
}

TEST(OffspringBatch, TheBudgetHoldsExactlyWhenItIsNotAMultipleOfTheBatch) {
  const Instance inst = testing::small_instance(3, 14, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  for (std::int64_t budget : {1, 2, 7, 101}) {
    Rng rng(4);
    const MemeticResult r = run_memetic(inst, tm, batched(Objective::distance, 4, 2, budget), rng);
    EXPECT_EQ(r.iterations, budget);
    EXPECT_EQ(r.stop_reason, "max_iterations");
  }
}

TEST(OffspringBatch, InvalidBatchesAndThreadCountsAreRefused) {
  for (int batch : {0, -1, 65}) EXPECT_FALSE(batched(Objective::makespan, batch, 0, 10).invalid_reason().empty());
  for (int threads : {-1, 65}) EXPECT_FALSE(batched(Objective::makespan, 2, threads, 10).invalid_reason().empty());
  EXPECT_TRUE(batched(Objective::makespan, 64, 64, 10).invalid_reason().empty());
}

TEST(BatchRunner, RunsEveryJobOnceOnEveryBatch) {
  BatchRunner runner(3);
  EXPECT_EQ(runner.threads(), 3u);
  for (std::size_t jobs : {0, 1, 2, 5, 40}) {
    std::vector<std::atomic<int>> runs(jobs);
    std::vector<std::size_t> thread_of(jobs, 99);
    runner.run(jobs, [&](std::size_t k, std::size_t thread) {
      ++runs[k];
      thread_of[k] = thread;
    });
    for (std::size_t k = 0; k < jobs; ++k) {
      EXPECT_EQ(runs[k].load(), 1) << k << " of " << jobs;
      EXPECT_LT(thread_of[k], 3u);
    }
  }
}

TEST(BatchRunner, CarriesTheLowestFailingJobsExceptionAfterAllEnd) {
  BatchRunner runner(2);
  std::atomic<int> ended{0};
  try {
    runner.run(6, [&](std::size_t k, std::size_t) {
      ++ended;
      if (k == 2 || k == 4) throw std::runtime_error("job " + std::to_string(k));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 2");
  }
  EXPECT_EQ(ended.load(), 6);
  // The runner is still usable.
  std::atomic<int> again{0};
  runner.run(3, [&](std::size_t, std::size_t) { ++again; });
  EXPECT_EQ(again.load(), 3);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
