// Draws and encodes frames on a worker thread while the simulation steps.
//
// On a 2-core machine the renderer (llvmpipe) and the stepper then run side by
// side instead of in turn. The GL context lives entirely in the worker: the
// sinks are created there (so construction errors still surface before the
// first step) and snapshots reach it through a small bounded queue, so memory
// stays flat however long the run. Frame order and content are unchanged.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "sinks/frame_sink.hpp"

namespace gp::render {

class FramePipeline {
 public:
  using Factory = std::function<std::vector<std::unique_ptr<gp::FrameSink>>()>;
  // Runs factory on the worker; rethrows its exception here. queue_capacity bounds the snapshots in flight.
  explicit FramePipeline(Factory factory, std::size_t queue_capacity = 3);
  ~FramePipeline();  // finishes if finish() was not called
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  bool empty() const { return sink_count_ == 0; }
  // Queues a copy of the snapshot (blocks while the queue is full). Rethrows a worker error.
  void submit(ColumnSnapshot snap);
  // Drains the queue, finishes every sink (flush + trailer + rename), joins. Rethrows a worker error.
  void finish();
  std::vector<gp::FrameSinkReport> reports() const;

 private:
  void worker_main(Factory factory);
  void rethrow_if_failed();

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<ColumnSnapshot> queue_;
  std::size_t capacity_;
  bool closing_ = false, ready_ = false, joined_ = false;
  std::size_t sink_count_ = 0;
  std::exception_ptr error_;
  std::vector<gp::FrameSinkReport> reports_;
  std::thread worker_;
};

}  // namespace gp::render
