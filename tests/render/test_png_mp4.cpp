// Outputs: atomic PNG writes, and MP4 movies decoded back with libav*.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "mp4_encoder.hpp"
#include "png_writer.hpp"
#include "test_util.hpp"

using namespace gp::render;
namespace fs = std::filesystem;

namespace {

RgbaImage gradient(int w, int h, int frame) {
  RgbaImage img;
  img.width = w;
  img.height = h;
  img.pixels.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixels.data() + (static_cast<std::size_t>(y) * w + x) * 4;
      p[0] = static_cast<std::uint8_t>((x + 3 * frame) & 255);
      p[1] = static_cast<std::uint8_t>(y & 255);
      p[2] = static_cast<std::uint8_t>((x * y / 7 + frame) & 255);
      p[3] = 255;
    }
  return img;
}

struct Probe {
  std::string codec;
  int width = 0, height = 0;
  long decoded_frames = 0;
  double duration_s = 0;  // from the container
  double fps = 0;
};

// Opens the movie with libavformat and decodes every frame with libavcodec.
Probe probe(const fs::path& path) {
  Probe p;
  AVFormatContext* fmt = nullptr;
  REQUIRE(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) == 0);
  REQUIRE(avformat_find_stream_info(fmt, nullptr) >= 0);
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  REQUIRE(si >= 0);
  AVStream* st = fmt->streams[si];
  p.codec = avcodec_get_name(st->codecpar->codec_id);
  p.width = st->codecpar->width;
  p.height = st->codecpar->height;
  p.duration_s = fmt->duration / static_cast<double>(AV_TIME_BASE);
  p.fps = av_q2d(st->avg_frame_rate);
  const AVCodec* dec = avcodec_find_decoder(st->codecpar->codec_id);
  REQUIRE(dec);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, st->codecpar);
  REQUIRE(avcodec_open2(ctx, dec, nullptr) == 0);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) ++p.decoded_frames;
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == si && avcodec_send_packet(ctx, pkt) == 0) drain();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return p;
}

}  // namespace

TEST_CASE("write_png writes atomically: the PNG appears complete and no temp file is left", "[png]") {
  const auto dir = test::scratch_dir("png_atomic");
  const RgbaImage img = gradient(33, 17, 0);
  write_png(dir / "a.png", img);
  CHECK(fs::exists(dir / "a.png"));
  CHECK_FALSE(fs::exists(dir / "a.png.tmp"));
  const RgbaImage back = read_png(dir / "a.png");
  CHECK(back.width == 33);
  CHECK(back.height == 17);
  CHECK(back.pixels == img.pixels);  // lossless, alpha opaque
  CHECK_THROWS_AS(write_png(dir / "no_such_dir" / "b.png", img), PngError);
}

TEST_CASE("an MP4 decodes back as h264 with the frame count, size and duration asked for", "[mp4]") {
  const auto dir = test::scratch_dir("mp4_probe");
  for (auto [fps, frames] : {std::pair{30.0, 45}, std::pair{25.0, 10}, std::pair{29.97, 31}}) {
    const fs::path path = dir / ("movie_" + std::to_string(frames) + ".mp4");
    {
      Mp4Options opt;
      opt.fps = fps;
      Mp4Encoder enc(path, 320, 240, opt);
      for (int k = 0; k < frames; ++k) enc.add_frame(gradient(320, 240, k).pixels.data());
      CHECK(fs::exists(fs::path(path.string() + ".tmp")));  // in progress under the temp name
      CHECK_FALSE(fs::exists(path));
      enc.finish();
    }
    REQUIRE(fs::exists(path));
    CHECK_FALSE(fs::exists(fs::path(path.string() + ".tmp")));
    const Probe p = probe(path);
    INFO("fps " << fps << ", frames " << frames);
    CHECK(p.codec == "h264");
    CHECK(p.width == 320);
    CHECK(p.height == 240);
    CHECK(p.decoded_frames == frames);
    CHECK(p.fps == Approx(fps).epsilon(1e-3));
    CHECK(p.duration_s == Approx(frames / fps).margin(0.5 / fps));
  }
}

TEST_CASE("MP4 needs even dimensions and says so", "[mp4]") {
  const auto dir = test::scratch_dir("mp4_odd");
  try {
    Mp4Encoder enc(dir / "odd.mp4", 321, 240);
    FAIL("odd width accepted");
  } catch (const Mp4Error& e) {
    CHECK(std::string(e.what()).find("even") != std::string::npos);
    CHECK(std::string(e.what()).find("321x240") != std::string::npos);
  }
  CHECK(fs::is_empty(dir));  // nothing left behind
}

TEST_CASE("MP4 finish is idempotent and an encoder destroyed mid-run still leaves a playable movie", "[mp4]") {
  const auto dir = test::scratch_dir("mp4_interrupt");
  {
    Mp4Encoder enc(dir / "a.mp4", 64, 64);
    for (int k = 0; k < 7; ++k) enc.add_frame(gradient(64, 64, k).pixels.data());
    enc.finish();
    enc.finish();  // e.g. called again by an interruption path
    CHECK_THROWS_AS(enc.add_frame(gradient(64, 64, 0).pixels.data()), Mp4Error);
  }
  CHECK(probe(dir / "a.mp4").decoded_frames == 7);
  {
    Mp4Encoder enc(dir / "b.mp4", 64, 64);
    for (int k = 0; k < 5; ++k) enc.add_frame(gradient(64, 64, k).pixels.data());
    // no finish(): unwinding (an exception, an interrupted run) destroys the encoder
  }
  CHECK(probe(dir / "b.mp4").decoded_frames == 5);
  {
    Mp4Encoder enc(dir / "empty.mp4", 64, 64);
  }
  CHECK_FALSE(fs::exists(dir / "empty.mp4"));  // no frames: no movie, no temp file
  CHECK_FALSE(fs::exists(dir / "empty.mp4.tmp"));
}
