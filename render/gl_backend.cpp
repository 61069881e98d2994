#include "gl_backend.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "text.hpp"

namespace gp::render {
namespace {

using Vertex = GlRasteriser::Vertex;

// Every shape is a quad whose fragments know their offset from the shape's
// centre line, in pixels. The fragment shader turns that distance into
// coverage (a 1-pixel ramp at the outer radius) and into fill vs outline (a
// 1-pixel ramp at the inner radius), so a disk with its outline is ONE quad
// and needs no texture. On llvmpipe a texture fetch per pixel costs more than
// the whole analytic profile, and one quad instead of two halves the setup.
//
//   shape.xy  offset from the centre (pixels); x is 0 across a segment
//   shape.z   outer radius: coverage falls from 1 to 0 across z ± 0.5
//   shape.w   inner radius: fill turns into outline across w ± 0.5
//   sphere    1: the fill is shaded as a sphere (3D grains), 0: flat
// A sphere is an impostor: the same one quad, its normal taken from the disk
// coordinates (x, −y, √(1 − x² − y²)) / radius, lit by ambient plus diffuse
// light from the upper left, in front. The flat path multiplies by exactly 1.
// Plain shapes (rects, text, colour bar) are drawn without the shader.
constexpr const char* kVertexShader = R"(#version 120
attribute vec4 outline_colour;
attribute float sphere_flag;
varying vec4 shape;
varying vec4 fill;
varying vec4 outline;
varying float sphere;
void main() {
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
  shape = gl_MultiTexCoord0;
  fill = gl_Color;
  outline = outline_colour;
  sphere = sphere_flag;
}
)";

constexpr const char* kFragmentShader = R"(#version 120
varying vec4 shape;
varying vec4 fill;
varying vec4 outline;
varying float sphere;
const vec3 light = vec3(-0.40, 0.50, 0.7681146);  // unit length
const float ambient = 0.30;
void main() {
  float d = length(shape.xy);
  float cover = clamp(shape.z - d + 0.5, 0.0, 1.0);
  float lit = 1.0;
  if (sphere > 0.5) {
    vec2 p = shape.xy / shape.z;  // pixel y runs down, so the normal's y is −p.y
    vec3 n = vec3(p.x, -p.y, sqrt(max(0.0, 1.0 - dot(p, p))));
    lit = ambient + (1.0 - ambient) * max(dot(n, light), 0.0);
  }
  // Mixed premultiplied, so a translucent outline darkens the edge no more
  // than an outline drawn beneath the fill would.
  vec4 c = mix(vec4(fill.rgb * lit * fill.a, fill.a), vec4(outline.rgb * outline.a, outline.a),
               clamp(d - shape.w + 0.5, 0.0, 1.0));
  gl_FragColor = vec4(c.rgb / max(c.a, 1e-6), c.a * cover);
}
)";

constexpr GLuint kOutlineAttribute = 3;   // generic attribute slot of outline_colour
constexpr GLuint kSphereAttribute = 4;    // generic attribute slot of sphere_flag
constexpr float kPlain = 1e7f;            // "radius" of shapes without a round edge

inline void push(std::vector<Vertex>& v, float x, float y, Rgba fill, float sx = 0, float sy = 0,
                 float outer = kPlain, float inner = kPlain, Rgba outline = {}) {
  v.push_back({x, y, sx, sy, outer, inner, fill, outline.a ? outline : fill, 0.0f});
}

void quad(std::vector<Vertex>& v, Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgba col) {
  push(v, a.x, a.y, col); push(v, b.x, b.y, col); push(v, c.x, c.y, col);
  push(v, a.x, a.y, col); push(v, c.x, c.y, col); push(v, d.x, d.y, col);
}

void rect(std::vector<Vertex>& v, float x0, float y0, float x1, float y1, Rgba col) {
  quad(v, {x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, col);
}

// A disk of `radius` whose outer `outline_width` pixels are the outline colour.
// The quad reaches one pixel past the radius so the edge ramp is not cut off.
void disk(std::vector<Vertex>& v, Vec2 c, float radius, float outline_width, Rgba fill, Rgba outline, bool sphere) {
  const float h = radius + 1.0f;
  const float inner = outline_width > 0 ? radius - outline_width : radius + 1.0f;
  if (outline_width <= 0) outline = fill;
  const float lit = sphere ? 1.0f : 0.0f;
  const auto corner = [&](float sx, float sy) {
    v.push_back({c.x + sx, c.y + sy, sx, sy, radius, inner, fill, outline, lit});
  };
  corner(-h, -h); corner(h, -h); corner(h, h);
  corner(-h, -h); corner(h, h); corner(-h, h);
}

// A thick segment: the distance is measured across it only (shape.x = 0),
// so both long sides get the 1-pixel edge ramp and the ends are square.
void segment(std::vector<Vertex>& v, const Segment& s) {
  const float dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (!(len > 0)) return;
  const float half = 0.5f * s.width, h = half + 1.0f;
  const float nx = -dy / len, ny = dx / len;
  const auto corner = [&](Vec2 p, float side) {
    v.push_back({p.x + side * nx, p.y + side * ny, 0, side, half, half + 1.0f, s.colour, s.colour, 0.0f});
  };
  corner(s.a, h); corner(s.b, h); corner(s.b, -h);
  corner(s.a, h); corner(s.b, -h); corner(s.a, -h);
}

GLuint compile(GLenum kind, const char* source) {
  const GLuint sh = glCreateShader(kind);
  glShaderSource(sh, 1, &source, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(sh, sizeof log, nullptr, log);
    glDeleteShader(sh);
    throw GlError(std::string("compiling the ") + (kind == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                  " shader: " + log);
  }
  return sh;
}

}  // namespace

GlRasteriser::GlRasteriser(OffscreenContext& ctx, int samples) : ctx_(ctx) {
  ctx_.make_current();
  setup_msaa(samples);
  setup_shader();
}

GlRasteriser::~GlRasteriser() {
  ctx_.make_current();
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (rbo_) glDeleteRenderbuffers(1, &rbo_);
  if (program_) glDeleteProgram(program_);
}

void GlRasteriser::setup_shader() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glBindAttribLocation(program_, kOutlineAttribute, "outline_colour");
  glBindAttribLocation(program_, kSphereAttribute, "sphere_flag");
  glLinkProgram(program_);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    glDeleteProgram(program_);
    program_ = 0;
    throw GlError(std::string("linking the shape shader: ") + log);
  }
}

void GlRasteriser::setup_msaa(int samples) {
  if (samples <= 1) return;
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::min(samples, static_cast<int>(max_samples));
  if (samples <= 1) return;
  glGenRenderbuffers(1, &rbo_);
  glBindRenderbuffer(GL_RENDERBUFFER, rbo_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, ctx_.width(), ctx_.height());
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo_);
  const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, ctx_.target_framebuffer());
  if (!ok) {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &rbo_);
    fbo_ = rbo_ = 0;
    return;
  }
  samples_ = samples;
}

void GlRasteriser::flush(bool round) {
  if (verts_.empty()) return;
  // Plain shapes skip the shader: fixed-function colour fill costs llvmpipe
  // less than half as much per pixel, and the panels are most of the pixels.
  // A plain batch with no translucent colour skips blending too (without
  // multisampling plain shapes have no soft edges), halving its cost again.
  glUseProgram(round ? program_ : 0);
  const bool blend =
      round || std::any_of(verts_.begin(), verts_.end(), [](const Vertex& v) { return v.fill.a != 255; });
  if (blend)
    glEnable(GL_BLEND);
  else
    glDisable(GL_BLEND);
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &verts_[0].x);
  glTexCoordPointer(4, GL_FLOAT, sizeof(Vertex), &verts_[0].sx);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &verts_[0].fill);
  glVertexAttribPointer(kOutlineAttribute, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), &verts_[0].outline);
  glVertexAttribPointer(kSphereAttribute, 1, GL_FLOAT, GL_FALSE, sizeof(Vertex), &verts_[0].sphere);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(verts_.size()));
  verts_.clear();
}

void GlRasteriser::draw_layer(const DrawLayer& layer, int height) {
  if (!layer.clip.empty()) {
    const int x0 = static_cast<int>(std::floor(layer.clip.x0)), x1 = static_cast<int>(std::ceil(layer.clip.x1));
    const int y0 = static_cast<int>(std::floor(layer.clip.y0)), y1 = static_cast<int>(std::ceil(layer.clip.y1));
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, height - y1, x1 - x0, y1 - y0);  // GL's window y runs bottom-up
  } else {
    glDisable(GL_SCISSOR_TEST);
  }
  // Three draw calls per layer, in the layer's order: rects, then disks and
  // segments (shaded), then texts.
  auto& v = verts_;
  for (const RectItem& r : layer.rects) {
    const Rect& q = r.rect;
    if (r.fill.a) rect(v, q.x0, q.y0, q.x1, q.y1, r.fill);
    if (r.outline_width > 0 && r.outline.a) {
      const float h = 0.5f * r.outline_width;
      rect(v, q.x0 - h, q.y0 - h, q.x1 + h, q.y0 + h, r.outline);
      rect(v, q.x0 - h, q.y1 - h, q.x1 + h, q.y1 + h, r.outline);
      rect(v, q.x0 - h, q.y0 + h, q.x0 + h, q.y1 - h, r.outline);
      rect(v, q.x1 - h, q.y0 + h, q.x1 + h, q.y1 - h, r.outline);
    }
  }
  flush(false);
  for (const Disk& d : layer.disks) {
    // Hollow disks (voids) are rings: a transparent fill inside the outline.
    const float ow = d.outline.a ? std::min(d.outline_width, d.radius) : 0.0f;
    if (d.fill.a == 0 && ow <= 0) continue;
    disk(v, d.centre, d.radius, ow, d.fill, d.outline, d.sphere);
  }
  for (const Segment& s : layer.segments) segment(v, s);
  flush(true);
  for (const TextItem& t : layer.texts) {
    // Whole-pixel positions keep the integer-scaled glyph strokes crisp.
    TextItem snapped = t;
    snapped.pos = {std::round(t.pos.x), std::round(t.pos.y)};
    text_.clear();
    text_triangles(snapped, text_);
    for (const Vec2& p : text_) push(v, std::round(p.x), std::round(p.y), t.colour);
  }
  flush(false);
}

void GlRasteriser::draw_colour_bar(const ColourBar& bar) {
  const Rect& R = bar.rect;
  const int n = static_cast<int>(bar.stops.size());
  if (n < 2 || R.empty()) return;
  glDisable(GL_SCISSOR_TEST);
  // Stops run bottom → top; vertex colours interpolate between them.
  for (int k = 0; k + 1 < n; ++k) {
    const float ya = R.y1 - R.height() * k / (n - 1), yb = R.y1 - R.height() * (k + 1) / (n - 1);
    const Rgba ca = bar.stops[k], cb = bar.stops[k + 1];
    push(verts_, R.x0, ya, ca); push(verts_, R.x1, ya, ca); push(verts_, R.x1, yb, cb);
    push(verts_, R.x0, ya, ca); push(verts_, R.x1, yb, cb); push(verts_, R.x0, yb, cb);
  }
  flush(false);
}

void GlRasteriser::draw(const DrawList& list) {
  if (list.width != ctx_.width() || list.height != ctx_.height())
    throw GlError("draw list is " + std::to_string(list.width) + "x" + std::to_string(list.height) +
                  " but the context is " + std::to_string(ctx_.width()) + "x" + std::to_string(ctx_.height()));
  ctx_.make_current();
  const int W = list.width, H = list.height;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_ ? fbo_ : ctx_.target_framebuffer());
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, H, 0, -1, 1);  // pixel coordinates, y down (the draw list's convention)
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  // Separate alpha factors keep the framebuffer opaque under translucent shapes.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (fbo_) glEnable(GL_MULTISAMPLE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableVertexAttribArray(kOutlineAttribute);
  glEnableVertexAttribArray(kSphereAttribute);

  glDisable(GL_SCISSOR_TEST);
  const Rgba bg = list.background;
  glClearColor(bg.r / 255.f, bg.g / 255.f, bg.b / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);

  draw_layer(list.column, H);
  draw_layer(list.detail, H);
  draw_layer(list.overview, H);
  draw_layer(list.profiles, H);
  if (list.has_colour_bar) draw_colour_bar(list.colour_bar);
  draw_layer(list.overlay, H);

  // Leave fixed-function state behind: the UI's ImGui backend draws next.
  glDisable(GL_SCISSOR_TEST);
  glDisableVertexAttribArray(kOutlineAttribute);
  glDisableVertexAttribArray(kSphereAttribute);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glUseProgram(0);
  if (fbo_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx_.target_framebuffer());
    glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, ctx_.target_framebuffer());
  }
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw GlError("OpenGL error " + std::to_string(e) + " while drawing a frame");
}

void GlRasteriser::render(const DrawList& list, std::vector<std::uint8_t>& rgba) {
  draw(list);
  ctx_.read_rgba(rgba);
}

}  // namespace gp::render
