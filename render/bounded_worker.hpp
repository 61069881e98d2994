// Threads that take items from a small bounded queue. The frame pipeline uses
// two stages in a row: the simulation hands snapshots to the drawing thread,
// which hands images to the encoding thread(s), so on a 2-core machine
// stepping, drawing and encoding overlap instead of waiting for each other,
// and memory stays flat (at most `capacity` items waiting per stage).
//
// One thread handles the items in submission order (a movie's frames). With
// `threads` > 1 the threads share the queue and each item is handled once,
// concurrently and in no particular order (PNG frames, each its own file);
// `start` and `stop` then run on every thread.
//
// Errors: an exception thrown on a worker stops them all (queued items are
// dropped), still runs `stop`, and is rethrown to the producer by the next
// submit() or by finish(). An exception from `start` is rethrown by the
// constructor, so a stage that cannot start fails before any work is queued.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace gp::render {

template <class T>
class BoundedWorker {
 public:
  struct Stage {
    std::function<void()> start;     // first, on the worker (may be empty)
    std::function<void(T&)> handle;  // each item, in submission order
    std::function<void()> stop;      // last, on the worker, also after an error (may be empty)
  };

  BoundedWorker(Stage stage, std::size_t capacity, int threads = 1)
      : capacity_(std::max<std::size_t>(1, capacity)), threads_(static_cast<std::size_t>(std::max(1, threads))) {
    for (std::size_t k = 0; k < threads_; ++k) workers_.emplace_back([this, stage] { run(stage); });
    std::unique_lock lock(mu_);
    cv_.wait(lock, [&] { return started_ == threads_; });
    if (error_) {
      lock.unlock();
      join_all();
      std::rethrow_exception(error_);
    }
  }
  ~BoundedWorker() {
    try {
      finish();
    } catch (...) {
      // Destructors must not throw; owners call finish() to see errors.
    }
  }
  BoundedWorker(const BoundedWorker&) = delete;
  BoundedWorker& operator=(const BoundedWorker&) = delete;

  // Queues the item, blocking while `capacity` items wait. Rethrows a worker error.
  void submit(T item) {
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [&] { return queue_.size() < capacity_ || closing_; });
      if (error_) std::rethrow_exception(error_);
      if (closing_) return;
      queue_.push_back(std::move(item));
    }
    cv_.notify_all();
  }

  // Handles everything queued, runs `stop`, joins. Idempotent. Rethrows a worker error.
  void finish() {
    if (!joined_) {
      {
        std::lock_guard lock(mu_);
        closing_ = true;
      }
      cv_.notify_all();
      join_all();
    }
    std::lock_guard lock(mu_);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void join_all() {
    for (std::thread& t : workers_)
      if (t.joinable()) t.join();
    joined_ = true;
  }

  void fail(std::exception_ptr e) {
    std::lock_guard lock(mu_);
    if (!error_) error_ = e;
    queue_.clear();
    closing_ = true;
  }

  void run(const Stage& s) {
    try {
      if (s.start) s.start();
    } catch (...) {
      fail(std::current_exception());
      std::lock_guard lock(mu_);
      ++started_;
      cv_.notify_all();
      return;
    }
    {
      std::lock_guard lock(mu_);
      ++started_;
    }
    cv_.notify_all();
    for (;;) {
      T item;
      {
        std::unique_lock lock(mu_);
        cv_.wait(lock, [&] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) break;  // closing and drained
        item = std::move(queue_.front());
        queue_.pop_front();
      }
      cv_.notify_all();
      try {
        s.handle(item);
      } catch (...) {
        fail(std::current_exception());
        cv_.notify_all();
        break;
      }
    }
    try {
      if (s.stop) s.stop();
    } catch (...) {
      fail(std::current_exception());
    }
    cv_.notify_all();
  }

  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<T> queue_;
  std::size_t capacity_, threads_;
  std::size_t started_ = 0;  // workers past `start`
  bool closing_ = false, joined_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace gp::render
