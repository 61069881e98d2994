// The movie's colours: RGBA → BT.709 limited-range yuv420p, checked against
// the standard's formulas in double precision, and through a real MP4
// (encoded, decoded with libavcodec, converted back with the inverse matrix).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "mp4_encoder.hpp"
#include "test_util.hpp"
#include "yuv420.hpp"

using namespace gp::render;
namespace fs = std::filesystem;

namespace {

using Rgb = std::array<int, 3>;

// ITU-R BT.709, limited range, in double precision (the reference).
std::array<double, 3> bt709(double r, double g, double b) {
  const double kr = 0.2126, kb = 0.0722, kg = 1 - kr - kb;
  const double y = kr * r + kg * g + kb * b;  // 0…255
  return {16 + 219.0 / 255 * y, 128 + 224.0 / 255 * (b - y) / (2 * (1 - kb)),
          128 + 224.0 / 255 * (r - y) / (2 * (1 - kr))};
}

Rgb bt709_inverse(double Y, double Cb, double Cr) {
  const double kr = 0.2126, kb = 0.0722, kg = 1 - kr - kb;
  const double y = (Y - 16) * 255 / 219, pb = (Cb - 128) * 255 / 224, pr = (Cr - 128) * 255 / 224;
  const double r = y + 2 * (1 - kr) * pr, b = y + 2 * (1 - kb) * pb, g = (y - kr * r - kb * b) / kg;
  auto c = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); };
  return {c(r), c(g), c(b)};
}

struct Planes {
  int w, h;
  std::vector<std::uint8_t> y, u, v;
  Planes(int w_, int h_) : w(w_), h(h_), y(w_ * h_), u(w_ * h_ / 4), v(w_ * h_ / 4) {}
  Yuv420View view() { return {y.data(), u.data(), v.data(), w, w / 2}; }
};

std::vector<std::uint8_t> flat(int w, int h, Rgb c) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < px.size(); i += 4) px[i] = c[0], px[i + 1] = c[1], px[i + 2] = c[2], px[i + 3] = 255;
  return px;
}

const std::vector<Rgb> kColours = {{0, 0, 0},     {255, 255, 255}, {255, 0, 0},   {0, 255, 0},
                                   {0, 0, 255},   {128, 128, 128}, {68, 1, 84},   {253, 231, 37},
                                   {33, 145, 140}, {12, 13, 18}};

}  // namespace

TEST_CASE("flat colours convert to the BT.709 limited-range values within rounding", "[yuv]") {
  for (const Rgb& c : kColours) {
    Planes p(8, 6);
    const auto px = flat(8, 6, c);
    rgba_to_yuv420_bt709(px.data(), 8, 6, p.view());
    const auto want = bt709(c[0], c[1], c[2]);
    INFO("rgb " << c[0] << " " << c[1] << " " << c[2]);
    // Fixed point (2^-14) plus one rounding: at most half a code value off, plus a hair.
    for (auto y : p.y) CHECK(std::abs(y - want[0]) <= 0.5 + 1e-3);
    for (auto u : p.u) CHECK(std::abs(u - want[1]) <= 0.5 + 1e-3);
    for (auto v : p.v) CHECK(std::abs(v - want[2]) <= 0.5 + 1e-3);
  }
  // The range ends: black is Y 16, white Y 235, both with neutral chroma 128.
  Planes p(2, 2);
  auto px = flat(2, 2, {255, 255, 255});
  rgba_to_yuv420_bt709(px.data(), 2, 2, p.view());
  CHECK(int(p.y[0]) == 235);
  CHECK(int(p.u[0]) == 128);
  CHECK(int(p.v[0]) == 128);
}

TEST_CASE("each chroma sample is the mean of its 2x2 block and luma stays per pixel", "[yuv]") {
  // A checkerboard of two colours: luma alternates, chroma is that of their mean.
  const Rgb a{250, 20, 30}, b{10, 200, 90};
  const int w = 16, h = 8;
  std::vector<std::uint8_t> px(w * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgb& c = (x + y) % 2 ? b : a;
      std::uint8_t* q = &px[(y * w + x) * 4];
      q[0] = c[0], q[1] = c[1], q[2] = c[2], q[3] = 255;
    }
  Planes p(w, h);
  rgba_to_yuv420_bt709(px.data(), w, h, p.view());
  const auto ya = bt709(a[0], a[1], a[2]), yb = bt709(b[0], b[1], b[2]);
  const auto mean = bt709((a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0, (a[2] + b[2]) / 2.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) CHECK(std::abs(p.y[y * w + x] - ((x + y) % 2 ? yb : ya)[0]) <= 0.5 + 1e-3);
  for (auto u : p.u) CHECK(std::abs(u - mean[1]) <= 0.5 + 1e-3);
  for (auto v : p.v) CHECK(std::abs(v - mean[2]) <= 0.5 + 1e-3);
}

TEST_CASE("an MP4 of flat colours decodes back to the same colours", "[yuv][mp4]") {
  // Through x264 (crf 20; flat areas are coded nearly exactly) and libavcodec's
  // decoder, back to RGB with the inverse BT.709 matrix: within 3 of 255 per channel
  // (rounding in both conversions is ≤ 1.5; the rest is the codec).
  const auto dir = test::scratch_dir("yuv_roundtrip");
  const fs::path path = dir / "flat.mp4";
  const int w = 64, h = 48;
  {
    Mp4Encoder enc(path, w, h);
    for (const Rgb& c : kColours) enc.add_frame(flat(w, h, c).data());
    enc.finish();
  }
  AVFormatContext* fmt = nullptr;
  REQUIRE(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) == 0);
  REQUIRE(avformat_find_stream_info(fmt, nullptr) >= 0);
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  REQUIRE(si >= 0);
  const AVCodecParameters* par = fmt->streams[si]->codecpar;
  CHECK(par->format == AV_PIX_FMT_YUV420P);
  CHECK(par->color_space == AVCOL_SPC_BT709);
  CHECK(par->color_range == AVCOL_RANGE_MPEG);
  CHECK(par->chroma_location == AVCHROMA_LOC_CENTER);
  const AVCodec* dec = avcodec_find_decoder(par->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, par);
  REQUIRE(avcodec_open2(ctx, dec, nullptr) == 0);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  std::size_t k = 0;
  auto check_frames = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      REQUIRE(k < kColours.size());
      const Rgb& want = kColours[k++];
      const int x = w / 2, y = h / 2;  // the middle; a flat frame has no edges
      const Rgb got = bt709_inverse(frame->data[0][y * frame->linesize[0] + x],
                                    frame->data[1][y / 2 * frame->linesize[1] + x / 2],
                                    frame->data[2][y / 2 * frame->linesize[2] + x / 2]);
      INFO("frame " << k - 1 << ": want " << want[0] << " " << want[1] << " " << want[2] << ", got " << got[0] << " "
                    << got[1] << " " << got[2]);
      for (int c = 0; c < 3; ++c) CHECK(std::abs(got[c] - want[c]) <= 3);
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == si && avcodec_send_packet(ctx, pkt) == 0) check_frames();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  check_frames();
  CHECK(k == kColours.size());
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
}
