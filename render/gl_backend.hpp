// Rasterises a DrawList with legacy OpenGL 2 into an OffscreenContext: one
// client-side vertex array of coloured, textured triangles per layer.
//
// Anti-aliasing without multisampling: every disk is ONE quad textured with a
// mipmapped alpha disk whose edge is feathered over ~1.5 texels, so edges are
// smooth at any size (a disk outline is a second, larger quad beneath it).
// Thick segments are quads sampling the same texture across their width
// (feathered sides). Rects, text and the colour bar are pixel-aligned and
// drawn untextured. On llvmpipe this is several times
// faster than triangle fans under 4× MSAA, which stays available
// (samples > 1) for shapes that need it.
#pragma once

#include <cstdint>
#include <vector>

#include "draw_list.hpp"
#include "gl_context.hpp"

namespace gp::render {

class GlRasteriser {
 public:
  explicit GlRasteriser(OffscreenContext& ctx, int samples = 0);
  ~GlRasteriser();
  GlRasteriser(const GlRasteriser&) = delete;
  GlRasteriser& operator=(const GlRasteriser&) = delete;

  // Draws `list` (whose size must equal the context's) into the target framebuffer.
  void draw(const DrawList& list);
  // draw() then read the image back, top row first, RGBA.
  void render(const DrawList& list, std::vector<std::uint8_t>& rgba);

  int samples() const { return samples_; }  // 0: no multisampling

  struct Vertex {
    float x, y;
    float u, v;
    std::uint8_t r, g, b, a;
  };

 private:
  void setup_msaa(int samples);
  void setup_disk_texture();
  void draw_layer(const DrawLayer& layer, int height);
  void draw_colour_bar(const ColourBar& bar);
  void flush(bool textured);
  void ring(Vec2 centre, float r0, float r1, Rgba colour);
  const std::vector<Vec2>& unit_circle(int n);

  OffscreenContext& ctx_;
  unsigned fbo_ = 0, rbo_ = 0, disk_texture_ = 0;
  int samples_ = 0;
  std::vector<Vertex> verts_;           // reused across frames
  std::vector<Vec2> text_;              // reused
  std::vector<std::vector<Vec2>> circles_;  // unit circles by segment count
};

}  // namespace gp::render
