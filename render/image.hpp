// An 8-bit RGBA image, top row first (the order PNG and video use).
#pragma once

#include <cstdint>
#include <vector>

namespace gp::render {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width·height·4

  const std::uint8_t* at(int x, int y) const { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

}  // namespace gp::render
