#include "core/worker_pool.hpp"

namespace fmumaster {

WorkerPool::WorkerPool(const unsigned threads) {
  if (threads <= 1) return;
  for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::run(const std::size_t count, const std::function<void(std::size_t)>& task) {
  errors_.assign(count, nullptr);
  if (workers_.empty() || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  {
    std::unique_lock lock(mutex_);
    task_ = &task;
    count_ = count;
    next_ = 0;
    finished_ = 0;
    ++generation_;
    wake_.notify_all();
    done_.wait(lock, [&] { return finished_ == count_; });
    task_ = nullptr;
  }
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void WorkerPool::work() {
  std::size_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || (generation_ != seen && next_ < count_); });
    if (stopping_) return;
    while (task_ != nullptr && next_ < count_) {
      const std::size_t i = next_++;
      const std::function<void(std::size_t)>& task = *task_;  // stays until every task has finished
      lock.unlock();
      try {
        task(i);
      } catch (...) {
        errors_[i] = std::current_exception();
      }
      lock.lock();
      if (++finished_ == count_) done_.notify_all();
    }
    seen = generation_;
  }
}

}  // namespace fmumaster
