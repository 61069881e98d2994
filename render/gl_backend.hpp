// Rasterises a DrawList with OpenGL 2 (client-side vertex arrays and one
// small GLSL 1.20 shader) into an OffscreenContext: one draw call per layer.
//
// Anti-aliasing without multisampling: every disk, outline included, is ONE
// quad whose fragment shader computes coverage and fill-vs-outline from the
// distance to the centre (a 1-pixel ramp at each edge); a thick segment is a
// quad with the same ramp across its width. Rects, text and the colour bar are
// pixel-aligned and drawn with plain fixed-function colour, without blending
// when opaque. A Disk with `sphere` set (3D grains) is the same one quad, its
// fill shaded in that shader as a lit sphere (normal from the disk coordinates,
// ambient 0.3 plus diffuse from the upper left); flat disks are unchanged. On llvmpipe the main view's 1 230 disks of a 1280×720 frame
// took 12 ms as a mipmapped disk texture drawn twice per grain and take 2 ms
// this way (one thread); triangle fans under 4× MSAA were slower still. MSAA
// stays available (samples > 1) for shapes that need it.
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
    float x, y;                 // pixels
    float sx, sy, outer, inner; // offset from the shape's centre, outer and inner radius (pixels)
    Rgba fill, outline;
    float sphere;               // 1: shade the fill as a sphere, 0: flat
  };

 private:
  void setup_msaa(int samples);
  void setup_shader();
  void draw_layer(const DrawLayer& layer, int height);
  void draw_colour_bar(const ColourBar& bar);
  void flush(bool round);  // round: through the disk/segment shader

  OffscreenContext& ctx_;
  unsigned fbo_ = 0, rbo_ = 0, program_ = 0;
  int samples_ = 0;
  std::vector<Vertex> verts_;           // reused across frames
  std::vector<Vec2> text_;              // reused
};

}  // namespace gp::render
