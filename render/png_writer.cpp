#include "png_writer.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <system_error>
#include <vector>

// The stb implementations come from libstb (Debian's libstb-dev), so no
// STB_*_IMPLEMENTATION here.

namespace gp::render {

void write_png(const std::filesystem::path& path, const RgbaImage& img) {
  if (img.width <= 0 || img.height <= 0 || img.pixels.size() < static_cast<std::size_t>(img.width) * img.height * 4)
    throw PngError("PNG " + path.string() + ": empty or inconsistent image");
  // RGB: the frames are opaque, and 3 channels deflate faster and smaller.
  thread_local std::vector<std::uint8_t> rgb;
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  rgb.resize(n * 3);
  for (std::size_t i = 0; i < n; ++i) {
    rgb[3 * i] = img.pixels[4 * i];
    rgb[3 * i + 1] = img.pixels[4 * i + 1];
    rgb[3 * i + 2] = img.pixels[4 * i + 2];
  }
  // Frames are mostly flat colour: PNG filter 0 ("none") deflates them
  // smallest, and skipping stb's per-row search over all five filters makes
  // writing ~3× faster (≈25 ms instead of ≈65 ms at 1280×720).
  stbi_write_force_png_filter = 0;
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  if (!stbi_write_png(tmp.c_str(), img.width, img.height, 3, rgb.data(), img.width * 3)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw PngError("could not write PNG " + tmp.string());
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
