// ovoid::anim::ForkJoin — a fixed team of threads that runs one function on all of them and waits.
//
// For work split in a few equal parts many times over (the candidate pairs of each frame of a big
// scene, anim/check.cpp): the threads are started once and woken per run, which costs a few
// microseconds where starting threads per run costs tens. run(fn) calls fn(t) for every t in
// [0, threads()) — t = 0 on the calling thread — and returns when all have returned; the first
// exception thrown by any of them is rethrown by run (the others still finish). Nothing is shared
// by the team but what fn shares: fn must write only its own part.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ovoid::anim {

class ForkJoin {
 public:
  /// threads >= 1 (1: run calls fn(0) on the calling thread only).
  explicit ForkJoin(int threads);
  ~ForkJoin();
  ForkJoin(const ForkJoin&) = delete;
  ForkJoin& operator=(const ForkJoin&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  void run(const std::function<void(int)>& fn);

 private:
  void work(int t);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace ovoid::anim
