// PNG output via libpng (fast deflate settings, see png_writer.cpp), atomically:
// the file is written as "<name>.tmp" and renamed into place, so an interrupted
// run never leaves a half-written PNG under the real name. Thread-safe: the
// PNG frame sink writes on several threads at once.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "image.hpp"

namespace gp::render {

struct PngError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes an opaque RGB PNG (alpha dropped). Throws PngError.
void write_png(const std::filesystem::path& path, const RgbaImage& image);

// Reads a PNG as RGBA (tests, golden images). Throws PngError.
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace gp::render
