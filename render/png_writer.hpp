// PNG output, deflated by libdeflate (see png_writer.cpp), atomically:
// the file is written as "<name>.tmp" and renamed into place, so an interrupted
// run never leaves a half-written PNG under the real name. Thread-safe: the
// PNG frame sink writes on several threads at once.
#pragma once

#include <filesystem>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "image.hpp"

namespace gp::render {

struct PngError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// libdeflate's level for frames: bench/png_deflate measured it fastest at a size close to the best.
inline constexpr int kFramePngLevel = 1;

// An opaque RGB PNG of the image (alpha dropped), deflated at libdeflate's level 1 … 12, in memory.
std::vector<std::uint8_t> encode_png_rgb(const RgbaImage& image, int level);

// Writes an opaque RGB PNG (alpha dropped) at kFramePngLevel. Throws PngError.
void write_png(const std::filesystem::path& path, const RgbaImage& image);

// Reads a PNG as RGBA (tests, golden images). Throws PngError.
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace gp::render
