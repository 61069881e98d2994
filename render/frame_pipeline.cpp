#include "frame_pipeline.hpp"

#include <chrono>

namespace gp::render {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

FramePipeline::FramePipeline(Factory factory, std::size_t queue_capacity) {
  BoundedWorker<ColumnSnapshot>::Stage stage;
  stage.start = [this, f = std::move(factory)] {
    sinks_ = f();
    sink_count_ = sinks_.size();
  };
  stage.handle = [this](ColumnSnapshot& snap) {
    for (auto& s : sinks_) s->on_frame(snap);
  };
  // Finish even after an error, so a movie of the frames so far stays playable.
  stage.stop = [this] {
    std::exception_ptr first;
    std::vector<gp::FrameSinkReport> reps;
    for (auto& s : sinks_) {
      try {
        s->finish();
      } catch (...) {
        if (!first) first = std::current_exception();
      }
      reps.push_back(s->report());
    }
    sinks_.clear();  // the GL context and encoders go on the thread that made them
    {
      std::lock_guard lock(mu_);
      reports_ = std::move(reps);
    }
    if (first) std::rethrow_exception(first);
  };
  worker_ = std::make_unique<BoundedWorker<ColumnSnapshot>>(std::move(stage), queue_capacity);
}

void FramePipeline::submit(ColumnSnapshot snap) {
  const auto t0 = Clock::now();
  try {
    worker_->submit(std::move(snap));
  } catch (...) {
    submit_wait_s_ += since(t0);
    throw;
  }
  submit_wait_s_ += since(t0);
}

void FramePipeline::finish() {
  const auto t0 = Clock::now();
  try {
    worker_->finish();
  } catch (...) {
    finish_wait_s_ += since(t0);
    throw;
  }
  finish_wait_s_ += since(t0);
}

std::vector<gp::FrameSinkReport> FramePipeline::reports() const {
  std::lock_guard lock(mu_);
  return reports_;
}

}  // namespace gp::render
