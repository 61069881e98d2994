#include "frame_pipeline.hpp"

namespace gp::render {

FramePipeline::FramePipeline(Factory factory, std::size_t queue_capacity) : capacity_(std::max<std::size_t>(1, queue_capacity)) {
  worker_ = std::thread([this, f = std::move(factory)]() mutable { worker_main(std::move(f)); });
  std::unique_lock lock(mu_);
  cv_.wait(lock, [&] { return ready_; });
  if (error_) {
    lock.unlock();
    worker_.join();
    joined_ = true;
    std::rethrow_exception(error_);
  }
}

FramePipeline::~FramePipeline() {
  try {
    finish();
  } catch (...) {
    // Destructors must not throw; the run's own path calls finish() and reports errors.
  }
}

void FramePipeline::worker_main(Factory factory) {
  std::vector<std::unique_ptr<gp::FrameSink>> sinks;
  try {
    sinks = factory();
  } catch (...) {
    std::lock_guard lock(mu_);
    error_ = std::current_exception();
    ready_ = true;
    cv_.notify_all();
    return;
  }
  {
    std::lock_guard lock(mu_);
    sink_count_ = sinks.size();
    ready_ = true;
  }
  cv_.notify_all();
  for (;;) {
    ColumnSnapshot snap;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) break;  // closing and drained
      snap = std::move(queue_.front());
      queue_.pop_front();
    }
    cv_.notify_all();
    try {
      for (auto& s : sinks) s->on_frame(snap);
    } catch (...) {
      std::lock_guard lock(mu_);
      if (!error_) error_ = std::current_exception();
      queue_.clear();
      closing_ = true;
      cv_.notify_all();
      break;
    }
  }
  // Finish even after an error, so a movie of the frames so far stays playable.
  std::vector<gp::FrameSinkReport> reps;
  for (auto& s : sinks) {
    try {
      s->finish();
    } catch (...) {
      std::lock_guard lock(mu_);
      if (!error_) error_ = std::current_exception();
    }
    reps.push_back(s->report());
  }
  std::lock_guard lock(mu_);
  reports_ = std::move(reps);
}

void FramePipeline::rethrow_if_failed() {
  std::lock_guard lock(mu_);
  if (error_) std::rethrow_exception(error_);
}

void FramePipeline::submit(ColumnSnapshot snap) {
  {
    std::unique_lock lock(mu_);
    cv_.wait(lock, [&] { return queue_.size() < capacity_ || closing_; });
    if (error_) std::rethrow_exception(error_);
    if (closing_) return;
    queue_.push_back(std::move(snap));
  }
  cv_.notify_all();
}

void FramePipeline::finish() {
  if (joined_) return;
  {
    std::lock_guard lock(mu_);
    closing_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  joined_ = true;
  rethrow_if_failed();
}

std::vector<gp::FrameSinkReport> FramePipeline::reports() const {
  std::lock_guard lock(mu_);
  return reports_;
}

}  // namespace gp::render
