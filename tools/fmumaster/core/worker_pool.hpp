// A fixed set of threads that runs a batch of independent tasks and waits for all of them
// (the parallel steps of the Jacobi master). A task's exception is kept and the one of the
// lowest-numbered failing task is rethrown, so a failure reads the same on every run.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fmumaster {

class WorkerPool {
 public:
  // threads <= 1: no threads at all, run() calls the tasks in order on the caller's thread.
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Calls task(i) for i in [0, count), on the workers, and returns when all are done.
  void run(std::size_t count, const std::function<void(std::size_t)>& task);

 private:
  void work();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0, next_ = 0, finished_ = 0;
  std::size_t generation_ = 0;
  bool stopping_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace fmumaster
