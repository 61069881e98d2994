#include "png_writer.hpp"

#include <png.h>
#include <stb/stb_image.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <system_error>

// stb_image (reading) comes from libstb (Debian's libstb-dev), so no
// STB_IMAGE_IMPLEMENTATION here.

namespace gp::render {
namespace {

// libpng reports errors by longjmp; this C-style function keeps every object
// with a destructor outside the jump's reach.
struct PngStatus {
  std::jmp_buf jump;
  char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp msg) {
  auto* st = static_cast<PngStatus*>(png_get_error_ptr(png));
  std::snprintf(st->message, sizeof st->message, "%s", msg);
  std::longjmp(st->jump, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

// Deflate level 1, no row filter, default strategy: our frames are mostly flat
// colour, so the filter search and deeper matching buy little. On 1280×720
// frames of 2d_hertz_weak this encodes in ~12–15 ms against ~37 ms for
// stb_image_write (level 8, filter 0) at the same size (~212 KB against
// ~215 KB); bench/png_deflate compares all the settings.
bool encode(std::FILE* file, const RgbaImage& img, PngStatus& st) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &st, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (setjmp(st.jump)) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  if (!info) png_error(png, "out of memory");
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_NONE);
  png_write_info(png, info);
  // RGB: the frames are opaque; libpng drops the alpha byte of each pixel as it writes.
  png_set_filler(png, 0, PNG_FILLER_AFTER);
  const std::size_t stride = static_cast<std::size_t>(img.width) * 4;
  for (int y = 0; y < img.height; ++y) png_write_row(png, img.pixels.data() + static_cast<std::size_t>(y) * stride);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(const std::filesystem::path& path, const RgbaImage& img) {
  if (img.width <= 0 || img.height <= 0 || img.pixels.size() < static_cast<std::size_t>(img.width) * img.height * 4)
    throw PngError("PNG " + path.string() + ": empty or inconsistent image");
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw PngError("could not write PNG " + tmp.string() + ": " + std::strerror(errno));
  PngStatus st;
  const bool encoded = encode(file, img, st);
  const bool closed = std::fclose(file) == 0;  // a full disk may only show here
  if (!encoded || !closed) {
    const std::string why = encoded ? std::strerror(errno) : st.message;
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
