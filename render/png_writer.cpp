#include "png_writer.hpp"

#include <libdeflate.h>
#include <stb/stb_image.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

// stb_image (reading) comes from libstb (Debian's libstb-dev), so no
// STB_IMAGE_IMPLEMENTATION here.

namespace gp::render {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t x) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(x >> shift));
}

// A PNG chunk: length, type, data, and the CRC-32 of type and data.
void put_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t n) {
  put_u32(out, static_cast<std::uint32_t>(n));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + n);
  put_u32(out, static_cast<std::uint32_t>(libdeflate_crc32(0, out.data() + type_at, n + 4)));
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

// The PNG container is a few fixed chunks; the work is the deflate of the scanlines, done here by
// libdeflate in one call (whole-buffer compression, no streaming state), which zlib and so libpng
// cannot use. Filter none: our frames are mostly flat colour, where filters buy little
// (bench/png_deflate compares).
std::vector<std::uint8_t> encode_png_rgb(const RgbaImage& img, int level) {
  const std::size_t w = static_cast<std::size_t>(img.width), h = static_cast<std::size_t>(img.height);
  // Scanlines: a filter byte (0) and the RGB bytes of each pixel (the frames are opaque: alpha dropped).
  std::vector<std::uint8_t> raw(h * (1 + 3 * w));
  std::uint8_t* o = raw.data();
  for (std::size_t y = 0; y < h; ++y) {
    *o++ = 0;
    const std::uint8_t* p = img.pixels.data() + y * w * 4;
    for (std::size_t x = 0; x < w; ++x, p += 4, o += 3) o[0] = p[0], o[1] = p[1], o[2] = p[2];
  }
  std::unique_ptr<libdeflate_compressor, CompressorDeleter> comp(libdeflate_alloc_compressor(level));
  if (!comp) throw PngError("PNG: out of memory for the compressor");
  std::vector<std::uint8_t> idat(libdeflate_zlib_compress_bound(comp.get(), raw.size()));
  const std::size_t n = libdeflate_zlib_compress(comp.get(), raw.data(), raw.size(), idat.data(), idat.size());
  if (n == 0) throw PngError("PNG: deflate failed");  // cannot happen with the bound's buffer

  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.reserve(n + 64);
  std::vector<std::uint8_t> ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(w));
  put_u32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, filter method 0, no interlace
  put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
  put_chunk(out, "IDAT", idat.data(), n);
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

void write_png(const std::filesystem::path& path, const RgbaImage& img) {
  if (img.width <= 0 || img.height <= 0 || img.pixels.size() < static_cast<std::size_t>(img.width) * img.height * 4)
    throw PngError("PNG " + path.string() + ": empty or inconsistent image");
  const std::vector<std::uint8_t> bytes = encode_png_rgb(img, kFramePngLevel);
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw PngError("could not write PNG " + tmp.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;  // a full disk may only show here
  if (!written || !closed) {
    const std::string why = std::strerror(written ? errno : write_errno);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw PngError("could not write PNG " + tmp.string() + ": " + why);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw PngError("could not rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

RgbaImage read_png(const std::filesystem::path& path) {
  int w = 0, h = 0, comp = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &comp, 4);
  if (!data) throw PngError("could not read PNG " + path.string() + ": " + stbi_failure_reason());
  RgbaImage img;
  img.width = w;
  img.height = h;
  img.pixels.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace gp::render
