// Where frames go. The run driver calls a FrameSink at the scene's frame
// interval; the renderer (render/) implements it for PNG frames and MP4
// movies. The core only knows this interface, so it never depends on GL.
#pragma once

#include <string>

#include "observers/snapshot.hpp"

namespace gp {

struct FrameSinkReport {
  std::string kind;          // "png" or "mp4"
  std::string path;          // folder or file written
  long frames = 0;
  double render_s = 0.0;     // wall time spent drawing (s)
  double encode_s = 0.0;     // wall time spent encoding/writing (s)
  std::string error;         // non-empty: this output failed there (the frames before it are kept)
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void on_frame(const ColumnSnapshot& snap) = 0;
  // Completes the output (flushes encoder, writes trailer, renames into place).
  // Called on normal end and on interruption alike.
  virtual void finish() = 0;
  virtual FrameSinkReport report() const = 0;
};

}  // namespace gp
