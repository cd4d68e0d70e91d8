#include "heuristics/memetic/batch_runner.h"

#include <cstdint>

namespace rescueplan::heuristics::memetic {

BatchRunner::BatchRunner(std::size_t threads) {
  for (std::size_t t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

BatchRunner::~BatchRunner() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void BatchRunner::run(std::size_t jobs, const Job& job) {
  if (jobs == 0) return;
  {
    std::lock_guard lock(mutex_);
    job_ = &job;
    jobs_ = jobs;
    next_ = 0;
    busy_ = threads();
    failures_.assign(jobs, nullptr);
    ++generation_;
  }
  wake_.notify_all();
  take_jobs(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return busy_ == 0; });
  job_ = nullptr;
  for (const std::exception_ptr& f : failures_)
    if (f) std::rethrow_exception(f);
}

void BatchRunner::take_jobs(std::size_t thread) {
  for (;;) {
    std::size_t k;
    {
      std::lock_guard lock(mutex_);
      if (next_ == jobs_) {
        if (--busy_ == 0) done_.notify_one();
        return;
      }
      k = next_++;
    }
    try {
      (*job_)(k, thread);
    } catch (...) {
      std::lock_guard lock(mutex_);
      failures_[k] = std::current_exception();
    }
  }
}

void BatchRunner::work(std::size_t thread) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
      if (quit_) return;
      seen = generation_;
    }
    take_jobs(thread);
  }
}

}  // namespace rescueplan::heuristics::memetic
