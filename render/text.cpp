#include "text.hpp"

#include <algorithm>
#include <cstring>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace gp::render {

// stb_easy_font glyphs occupy rows 0..7 of a 12-unit line; a little more
// letter spacing than stb's default reads better once scaled up.
namespace {
constexpr float kGlyphHeight = 8.0f;
constexpr float kLineHeight = 12.0f;
struct SpacingInit {
  SpacingInit() { stb_easy_font_spacing(0.5f); }
} spacing_init;
}  // namespace

float text_width(const std::string& text, float scale) {
  return scale * static_cast<float>(stb_easy_font_width(const_cast<char*>(text.c_str())));
}

std::string fit_text(std::initializer_list<std::string> options, float max_width, float scale) {
  for (const std::string& s : options)
    if (text_width(s, scale) <= max_width) return s;
  return {};
}

float text_height(float scale) { return scale * kGlyphHeight; }
float line_height(float scale) { return scale * kLineHeight; }

int text_triangles(const TextItem& item, std::vector<Vec2>& tris) {
  // stb truncates silently when the buffer is short. Its "~270 bytes per
  // character" is an average: a digit like 8 needs up to 20 quads × 4
  // vertices × 16 bytes, so size for the worst glyph.
  thread_local std::vector<unsigned char> buf;
  buf.resize(1024 + item.text.size() * 20 * 4 * 16);
  const int quads = stb_easy_font_print(0, 0, const_cast<char*>(item.text.c_str()), nullptr,
                                        buf.data(), static_cast<int>(buf.size()));
  float x0 = item.pos.x;
  if (item.align != Align::Left) {
    const float w = text_width(item.text, item.scale);
    x0 -= item.align == Align::Right ? w : 0.5f * w;
  }
  const float s = item.scale;
  auto vertex = [&](int q, int k) {
    float v[2];
    std::memcpy(v, buf.data() + (q * 4 + k) * 16, sizeof v);
    if (item.vertical)  // rotated 90° counter-clockwise about pos: reads bottom → top
      return Vec2{item.pos.x + s * v[1], item.pos.y - (x0 - item.pos.x) - s * v[0]};
    return Vec2{x0 + s * v[0], item.pos.y + s * v[1]};
  };
  for (int q = 0; q < quads; ++q) {
    const Vec2 a = vertex(q, 0), b = vertex(q, 1), c = vertex(q, 2), d = vertex(q, 3);
    tris.insert(tris.end(), {a, b, c, a, c, d});
  }
  return quads * 6;
}

}  // namespace gp::render
