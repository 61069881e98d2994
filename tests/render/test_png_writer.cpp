// The frames' PNG writer (libdeflate, hand-made chunks) read back by two decoders it does not
// share code with: stb_image (whole file) and zlib (each chunk's CRC-32, the IDAT inflated).
#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include <zlib.h>

#include "png_writer.hpp"
#include "test_util.hpp"

using namespace gp::render;

namespace {

RgbaImage test_image(int w, int h, bool noise) {
  RgbaImage img;
  img.width = w, img.height = h;
  img.pixels.resize(std::size_t(w) * h * 4);
  std::mt19937 rng(7);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixels.data() + (std::size_t(y) * w + x) * 4;
      p[0] = noise ? std::uint8_t(rng()) : std::uint8_t(x < w / 2 ? 20 : 230);
      p[1] = noise ? std::uint8_t(rng()) : std::uint8_t(y & 255);
      p[2] = noise ? std::uint8_t(rng()) : 90;
      p[3] = 255;
    }
  return img;
}

std::uint32_t be32(const std::uint8_t* p) { return std::uint32_t(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3]; }

}  // namespace

TEST_CASE("A frame PNG holds exactly the pixels drawn: stb_image and zlib decode it, every chunk's CRC checks", "[png]") {
  const auto dir = test::scratch_dir("png_writer");
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {1280, 720}})
    for (bool noise : {false, true}) {
      INFO(w << "×" << h << (noise ? " noise" : " flat"));
      const RgbaImage img = test_image(w, h, noise);
      const auto bytes = encode_png_rgb(img, kFramePngLevel);
      // zlib: the signature, IHDR, the CRC of every chunk, and the inflated scanlines.
      REQUIRE(bytes.size() > 8 + 25 + 12 + 12);
      CHECK(std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0);
      std::vector<std::uint8_t> idat;
      std::vector<std::string> types;
      for (std::size_t at = 8; at + 12 <= bytes.size();) {
        const std::uint32_t n = be32(&bytes[at]);
        REQUIRE(at + 12 + n <= bytes.size());
        types.emplace_back(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
        CHECK(crc32(0, &bytes[at + 4], n + 4) == be32(&bytes[at + 8 + n]));
        if (types.back() == "IHDR") {
          CHECK(be32(&bytes[at + 8]) == std::uint32_t(w));
          CHECK(be32(&bytes[at + 12]) == std::uint32_t(h));
          CHECK(bytes[at + 16] == 8);  // bit depth
          CHECK(bytes[at + 17] == 2);  // RGB
        }
        if (types.back() == "IDAT") idat.insert(idat.end(), &bytes[at + 8], &bytes[at + 8 + n]);
        at += 12 + n;
      }
      CHECK(types == std::vector<std::string>{"IHDR", "IDAT", "IEND"});
      std::vector<std::uint8_t> raw(std::size_t(h) * (1 + 3 * w));
      uLongf raw_size = raw.size();
      REQUIRE(uncompress(raw.data(), &raw_size, idat.data(), idat.size()) == Z_OK);
      REQUIRE(raw_size == raw.size());
      std::size_t wrong = 0;
      for (int y = 0; y < h; ++y) {
        wrong += raw[std::size_t(y) * (1 + 3 * w)] != 0;  // filter type none
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c) wrong += raw[std::size_t(y) * (1 + 3 * w) + 1 + 3 * x + c] != img.at(x, y)[c];
      }
      CHECK(wrong == 0);
      // stb_image, through the file write_png leaves.
      write_png(dir / "frame.png", img);
      const RgbaImage back = read_png(dir / "frame.png");
      REQUIRE(back.width == w);
      REQUIRE(back.height == h);
      CHECK(back.pixels == img.pixels);
    }
}
