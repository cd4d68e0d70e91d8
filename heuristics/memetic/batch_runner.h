#pragma once
// Runs the jobs of a batch on a fixed set of threads that persist from batch to batch: an offspring's
// education takes milliseconds, and starting a thread for each would cost a visible share of that on small
// instances. Which thread runs which job is left to the threads (the first free one takes the next job), so
// a job must not depend on it beyond the per-thread scratch the caller indexes by the thread number.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rescueplan::heuristics::memetic {

class BatchRunner {
 public:
  using Job = std::function<void(std::size_t job, std::size_t thread)>;

  // `threads` >= 1 threads in all, the caller's included (threads - 1 are started).
  explicit BatchRunner(std::size_t threads);
  ~BatchRunner();
  BatchRunner(const BatchRunner&) = delete;
  BatchRunner& operator=(const BatchRunner&) = delete;

  std::size_t threads() const { return workers_.size() + 1; }

  // Runs job(k, thread) for k in [0, jobs) and returns when all are done. An exception thrown by a job is
  // rethrown here (that of the lowest job number), after every job has ended.
  void run(std::size_t jobs, const Job& job);

 private:
  void work(std::size_t thread);
  void take_jobs(std::size_t thread);  // until none is left, then reports this thread done

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> workers_;
  const Job* job_ = nullptr;
  std::size_t jobs_ = 0, next_ = 0, busy_ = 0;
  std::uint64_t generation_ = 0;
  bool quit_ = false;
  std::vector<std::exception_ptr> failures_;
};

}  // namespace rescueplan::heuristics::memetic
