// Draws and encodes frames on worker threads while the simulation steps.
//
// On a 2-core machine the renderer (llvmpipe) and the stepper then run side by
// side instead of in turn (and the MP4 sink encodes on a third thread, see
// frame_sinks.hpp). The GL context lives entirely in the drawing worker: the
// sinks are created there (so construction errors still surface before the
// first step) and snapshots reach it through a small bounded queue, so memory
// stays flat however long the run. Frame order and content are unchanged.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "bounded_worker.hpp"
#include "sinks/frame_sink.hpp"

namespace gp::render {

class FramePipeline {
 public:
  using Factory = std::function<std::vector<std::unique_ptr<gp::FrameSink>>()>;
  // Runs factory on the worker; rethrows its exception here. queue_capacity bounds the snapshots in flight.
  explicit FramePipeline(Factory factory, std::size_t queue_capacity = 3);
  ~FramePipeline() = default;  // the worker's destructor finishes if finish() was not called
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  bool empty() const { return sink_count_ == 0; }
  // Queues a copy of the snapshot (blocks while the queue is full). A sink's own failure is not
  // thrown: it stops that sink, and reports() carries it. Rethrows any other worker error.
  void submit(ColumnSnapshot snap);
  // Drains the queue, finishes every sink (flush + trailer + rename), joins.
  void finish();
  std::vector<gp::FrameSinkReport> reports() const;
  // Wall time the producer (the stepping thread) spent in submit() — what the
  // frames held the simulation back — and in finish() draining the last frames.
  double submit_wait_s() const { return submit_wait_s_; }
  double finish_wait_s() const { return finish_wait_s_; }

 private:
  std::vector<std::unique_ptr<gp::FrameSink>> sinks_;  // touched only by the worker
  std::vector<std::string> errors_;                     // per sink, worker only: "" while it works
  std::size_t sink_count_ = 0;
  double submit_wait_s_ = 0, finish_wait_s_ = 0;  // producer side only
  mutable std::mutex mu_;
  std::vector<gp::FrameSinkReport> reports_;
  std::unique_ptr<BoundedWorker<ColumnSnapshot>> worker_;  // last: joined before the sinks go
};

}  // namespace gp::render
