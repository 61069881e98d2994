#include "frame_pipeline.hpp"

#include "run/wall_clock.hpp"

namespace gp::render {

FramePipeline::FramePipeline(Factory factory, std::size_t queue_capacity) {
  BoundedWorker<ColumnSnapshot>::Stage stage;
  stage.start = [this, f = std::move(factory)] {
    sinks_ = f();
    sink_count_ = sinks_.size();
    errors_.assign(sinks_.size(), std::string());
  };
  // A sink that fails (a full disk under the movie, an unwritable frame) is dropped alone: the
  // others go on, and its report carries the error for the run's summary.
  stage.handle = [this](ColumnSnapshot& snap) {
    for (std::size_t i = 0; i < sinks_.size(); ++i) {
      if (!errors_[i].empty()) continue;
      try {
        sinks_[i]->on_frame(snap);
      } catch (const std::exception& e) {
        errors_[i] = e.what();
      }
    }
  };
  // Finish every sink, a failed one too, so a movie of the frames so far stays playable.
  stage.stop = [this] {
    std::vector<gp::FrameSinkReport> reps;
    for (std::size_t i = 0; i < sinks_.size(); ++i) {
      try {
        sinks_[i]->finish();
      } catch (const std::exception& e) {
        if (errors_[i].empty()) errors_[i] = e.what();
      }
      reps.push_back(sinks_[i]->report());
      reps.back().error = errors_[i];
    }
    sinks_.clear();  // the GL context and encoders go on the thread that made them
    std::lock_guard lock(mu_);
    reports_ = std::move(reps);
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
