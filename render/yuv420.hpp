// RGBA → planar YUV 4:2:0 for the H.264 encoder: BT.709 matrix, limited
// ("TV") range, each chroma sample the mean of its 2×2 block (centre siting,
// which the encoder tags). This one conversion is all the movie needs, and
// done here it costs a tenth of libswscale's generic path on the frames we
// make (0.16 vs 2.7 ms per 1280×720 frame on this AVX-512 machine, measured),
// which matters once drawing and encoding share two cores with the stepper.
#pragma once

#include <cstdint>

namespace gp::render {

struct Yuv420View {
  std::uint8_t* y;
  std::uint8_t* u;
  std::uint8_t* v;
  int y_stride, c_stride;  // bytes per row of the luma and chroma planes
};

// rgba: width·height pixels, 4 bytes each, rows top first; width and height even.
// Alpha is ignored (the frames are opaque).
void rgba_to_yuv420_bt709(const std::uint8_t* rgba, int width, int height, const Yuv420View& out);

}  // namespace gp::render
