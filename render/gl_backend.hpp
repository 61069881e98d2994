// Rasterises a DrawList with legacy OpenGL 2 (client-side vertex arrays of
// coloured triangles: disks as fans, thick segments and rects as quads, text
// from stb_easy_font's quads) into an OffscreenContext.
//
// Anti-aliasing: drawing goes into a 4× multisampled FBO that is resolved
// (glBlitFramebuffer) into the context's target framebuffer; without FBO
// support it draws there directly, aliased.
#pragma once

#include <cstdint>
#include <vector>

#include "draw_list.hpp"
#include "gl_context.hpp"

namespace gp::render {

class GlRasteriser {
 public:
  explicit GlRasteriser(OffscreenContext& ctx, int samples = 4);
  ~GlRasteriser();
  GlRasteriser(const GlRasteriser&) = delete;
  GlRasteriser& operator=(const GlRasteriser&) = delete;

  // Draws `list` (whose size must equal the context's) into the target framebuffer.
  void draw(const DrawList& list);
  // draw() then read the image back, top row first, RGBA.
  void render(const DrawList& list, std::vector<std::uint8_t>& rgba);

  int samples() const { return samples_; }  // 0 when multisampling is unavailable

  struct Vertex {
    float x, y;
    std::uint8_t r, g, b, a;
  };

 private:
  void setup_msaa(int samples);
  void draw_layer(const DrawLayer& layer, int height);
  void draw_colour_bar(const ColourBar& bar);
  void flush();
  const std::vector<Vec2>& unit_circle(int n);

  OffscreenContext& ctx_;
  unsigned fbo_ = 0, rbo_ = 0;
  int samples_ = 0;
  std::vector<Vertex> verts_;           // reused across frames
  std::vector<Vec2> text_;              // reused
  std::vector<std::vector<Vec2>> circles_;  // unit circles by segment count
};

}  // namespace gp::render
