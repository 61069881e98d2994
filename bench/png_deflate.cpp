// Which PNG encoder settings write our frames fastest at an acceptable size:
// stb_image_write (compression level × filter), libpng/zlib (level × strategy ×
// filter) and the frames' own writer on libdeflate (level; render/png_writer.cpp),
// each encoding the given frames into memory (no disk),
// REPEAT times, on one thread. Prints the median ms per frame and the mean
// size, fastest first.
//
//   build/render/png_deflate [--repeat N] frame.png …   (frames of a real run, e.g. --set render.frames=…)
#include <png.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <zlib.h>

#include "png_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

struct Frame {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
};

using Encoder = std::function<std::size_t(const Frame&)>;  // returns the encoded size

std::size_t stb_encode(const Frame& f, int level, int filter) {
  stbi_write_png_compression_level = level;
  stbi_write_force_png_filter = filter;
  std::size_t size = 0;
  auto count = [](void* ctx, void*, int n) { *static_cast<std::size_t*>(ctx) += static_cast<std::size_t>(n); };
  stbi_write_png_to_func(count, &size, f.w, f.h, 3, f.rgb.data(), f.w * 3);
  return size;
}

std::size_t png_encode(const Frame& f, int level, int strategy, int filters, int window_bits = 15) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::size_t size = 0;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return 0;
  }
  png_set_write_fn(
      png, &size, [](png_structp p, png_bytep, png_size_t n) { *static_cast<std::size_t*>(png_get_io_ptr(p)) += n; },
      nullptr);
  png_set_IHDR(png, info, f.w, f.h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  png_set_compression_strategy(png, strategy);
  png_set_filter(png, 0, filters);
  png_set_compression_window_bits(png, window_bits);
  png_write_info(png, info);
  for (int y = 0; y < f.h; ++y) png_write_row(png, f.rgb.data() + static_cast<std::size_t>(y) * f.w * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return size;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::vector<Frame> frames;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
      continue;
    }
    Frame f;
    int comp = 0;
    unsigned char* data = stbi_load(argv[i], &f.w, &f.h, &comp, 3);
    if (!data) {
      std::fprintf(stderr, "png_deflate: cannot read %s\n", argv[i]);
      return 2;
    }
    f.rgb.assign(data, data + static_cast<std::size_t>(f.w) * f.h * 3);
    stbi_image_free(data);
    frames.push_back(std::move(f));
  }
  if (frames.empty()) {
    std::fprintf(stderr, "usage: png_deflate [--repeat N] frame.png ...\n");
    return 2;
  }

  struct Case {
    std::string name;
    Encoder enc;
  };
  std::vector<Case> cases;
  for (int level : {1, 2, 4, 8})
    for (int filter : {0, 1, 2, -1})
      cases.push_back({"stb level " + std::to_string(level) + " filter " + std::to_string(filter),
                       [=](const Frame& f) { return stb_encode(f, level, filter); }});
  const std::pair<int, const char*> strategies[] = {{Z_DEFAULT_STRATEGY, "default"}, {Z_RLE, "rle"},
                                                    {Z_FILTERED, "filtered"}, {Z_HUFFMAN_ONLY, "huffman"}};
  const std::pair<int, const char*> filters[] = {
      {PNG_FILTER_NONE, "none"}, {PNG_FILTER_SUB, "sub"}, {PNG_FILTER_UP, "up"}, {PNG_ALL_FILTERS, "all"}};
  for (int level : {1, 3, 6})
    for (auto [s, sname] : strategies)
      for (auto [fl, fname] : filters)
        cases.push_back({"libpng level " + std::to_string(level) + " " + sname + " filter " + fname,
                         [=](const Frame& f) { return png_encode(f, level, s, fl); }});

  for (int bits : {9, 11, 13})
    cases.push_back({"libpng level 1 default filter none window " + std::to_string(bits),
                     [=](const Frame& f) { return png_encode(f, 1, Z_DEFAULT_STRATEGY, PNG_FILTER_NONE, bits); }});

  for (int level : {1, 2, 4, 6})
    cases.push_back({"libdeflate level " + std::to_string(level) + " filter none (the frames' writer)", [=](const Frame& f) {
                       gp::render::RgbaImage img;
                       img.width = f.w, img.height = f.h;
                       img.pixels.resize(static_cast<std::size_t>(f.w) * f.h * 4);
                       for (std::size_t i = 0; i < static_cast<std::size_t>(f.w) * f.h; ++i)
                         for (int c = 0; c < 3; ++c) img.pixels[4 * i + c] = f.rgb[3 * i + c];
                       return gp::render::encode_png_rgb(img, level).size();
                     }});

  struct Result {
    std::string name;
    double ms;
    double bytes;
  };
  std::vector<Result> results;
  for (const Case& c : cases) {
    std::vector<double> per_frame;
    double bytes = 0;
    for (int r = 0; r < repeat; ++r)
      for (const Frame& f : frames) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::size_t n = c.enc(f);
        per_frame.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        if (r == 0) bytes += static_cast<double>(n);
      }
    results.push_back({c.name, median(per_frame), bytes / static_cast<double>(frames.size())});
  }
  std::sort(results.begin(), results.end(), [](const Result& a, const Result& b) { return a.ms < b.ms; });
  std::printf("%zu frames of %d x %d, %d repeats; median ms per frame, mean KB\n", frames.size(), frames[0].w,
              frames[0].h, repeat);
  for (const Result& r : results) std::printf("%8.2f ms  %8.1f KB  %s\n", r.ms, r.bytes / 1024, r.name.c_str());
  return 0;
}
