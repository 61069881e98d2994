// H.264 MP4 movies, encoded in process with libavformat/libavcodec (libx264),
// from RGBA frames converted to yuv420p (BT.709, limited range) by yuv420.hpp.
//
// The movie is written to "<path>.tmp" and renamed to <path> by finish(), so
// a crash never leaves a truncated movie under the real name; finish() also
// runs from the destructor, so an interruption (exception unwinding, Ctrl-C
// handled by the run driver) still yields a playable movie of the frames so far.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace gp::render {

struct Mp4Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Mp4Options {
  double fps = 30;                 // frames per second (any positive value; 29.97 works)
  int crf = 20;                    // x264 constant rate factor: 0 lossless … 51 worst; ~18 looks lossless
  std::string preset = "ultrafast"; // x264 speed/size trade-off (render.x264_preset)
  int threads = 1;                 // x264's own threads; the MP4 sink already encodes on a thread of its own
};

class Mp4Encoder {
 public:
  // Opens the encoder and the temp file. Throws Mp4Error (odd size, no libx264,
  // unwritable folder) — before any simulation time has been spent.
  Mp4Encoder(const std::filesystem::path& path, int width, int height, const Mp4Options& opt = {});
  ~Mp4Encoder();  // calls finish(), swallowing errors
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  // Appends one frame: width·height RGBA pixels, top row first. Throws Mp4Error.
  void add_frame(const std::uint8_t* rgba);
  // Flushes the encoder, writes the trailer and renames the temp file into
  // place. Idempotent. With no frames written, removes the temp file and
  // writes nothing. Throws Mp4Error (after cleaning up) if writing fails.
  void finish();

  long frames() const;
  bool finished() const;
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gp::render
