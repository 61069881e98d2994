#include "frame_pipeline.hpp"

#include "run/wall_clock.hpp"

namespace gp::render {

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
  AddElapsed timed(submit_wait_s_);
  worker_->submit(std::move(snap));
}

void FramePipeline::finish() {
  AddElapsed timed(finish_wait_s_);
  worker_->finish();
}

std::vector<gp::FrameSinkReport> FramePipeline::reports() const {
  std::lock_guard lock(mu_);
  return reports_;
}

}  // namespace gp::render
