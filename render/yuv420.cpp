#include "yuv420.hpp"


namespace gp::render {
namespace {

// BT.709 luma weights; limited range puts Y in 16…235 and Cb, Cr in 16…240.
constexpr double kKr = 0.2126, kKb = 0.0722, kKg = 1 - kKr - kKb;
constexpr double kYScale = 219.0 / 255.0, kCScale = 224.0 / 255.0;
constexpr int kShift = 14;  // fixed point: coefficient · 2^14 (sums of four pixels stay below 2^31)
constexpr int fixed(double c) { return static_cast<int>(c * (1 << kShift) + (c >= 0 ? 0.5 : -0.5)); }

constexpr int kYr = fixed(kYScale * kKr), kYg = fixed(kYScale * kKg), kYb = fixed(kYScale * kKb);
// Cb = (B − Y')/(2(1 − Kb)), Cr = (R − Y')/(2(1 − Kr)), written out per channel.
constexpr int kUr = fixed(kCScale * -kKr / (2 * (1 - kKb))), kUg = fixed(kCScale * -kKg / (2 * (1 - kKb))),
              kUb = fixed(kCScale * 0.5);
constexpr int kVr = fixed(kCScale * 0.5), kVg = fixed(kCScale * -kKg / (2 * (1 - kKr))),
              kVb = fixed(kCScale * -kKb / (2 * (1 - kKr)));
constexpr int kYOffset = (16 << kShift) + (1 << (kShift - 1));          // + ½ rounds
constexpr int kCOffset = (128 << (kShift + 2)) + (1 << (kShift + 1));  // chroma sums four pixels

}  // namespace

void rgba_to_yuv420_bt709(const std::uint8_t* rgba, int width, int height, const Yuv420View& out) {
  const long row_bytes = 4L * width;
  for (int y = 0; y + 1 < height; y += 2) {
    const std::uint8_t* __restrict top = rgba + y * row_bytes;
    const std::uint8_t* __restrict bottom = top + row_bytes;
    std::uint8_t* __restrict y0 = out.y + static_cast<long>(y) * out.y_stride;
    std::uint8_t* __restrict y1 = y0 + out.y_stride;
    std::uint8_t* __restrict u = out.u + static_cast<long>(y / 2) * out.c_stride;
    std::uint8_t* __restrict v = out.v + static_cast<long>(y / 2) * out.c_stride;
    // Separate simple loops so the compiler vectorises each.
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = top + 4 * x;
      const std::uint8_t* q = bottom + 4 * x;
      y0[x] = static_cast<std::uint8_t>((kYr * p[0] + kYg * p[1] + kYb * p[2] + kYOffset) >> kShift);
      y1[x] = static_cast<std::uint8_t>((kYr * q[0] + kYg * q[1] + kYb * q[2] + kYOffset) >> kShift);
    }
    for (int x = 0; x < width / 2; ++x) {
      const std::uint8_t* p = top + 8 * x;
      const std::uint8_t* q = bottom + 8 * x;
      const int r = p[0] + p[4] + q[0] + q[4], g = p[1] + p[5] + q[1] + q[5], b = p[2] + p[6] + q[2] + q[6];
      u[x] = static_cast<std::uint8_t>((kUr * r + kUg * g + kUb * b + kCOffset) >> (kShift + 2));
      v[x] = static_cast<std::uint8_t>((kVr * r + kVg * g + kVb * b + kCOffset) >> (kShift + 2));
    }
  }
}

}  // namespace gp::render
