#include "gl_backend.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "text.hpp"

namespace gp::render {
namespace {

using Vertex = GlRasteriser::Vertex;

// The disk texture: kTex² texels, alpha 1 inside radius kTexRadius, 0 outside,
// with a linear ramp of kFeather texels (mipmaps keep it ~1 px wide on screen).
constexpr int kTex = 256;
constexpr float kTexRadius = 126.0f;
constexpr float kFeather = 1.5f;
// Quads are enlarged by this factor so the texture's disk edge lands on the radius.
constexpr float kQuadScale = 0.5f * kTex / kTexRadius;

// Untextured shapes sample the texture's opaque centre.
inline void push(std::vector<Vertex>& v, float x, float y, Rgba c, float u = 0.5f, float t = 0.5f) {
  v.push_back({x, y, u, t, c.r, c.g, c.b, c.a});
}

void quad(std::vector<Vertex>& v, Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgba col) {
  push(v, a.x, a.y, col); push(v, b.x, b.y, col); push(v, c.x, c.y, col);
  push(v, a.x, a.y, col); push(v, c.x, c.y, col); push(v, d.x, d.y, col);
}

void rect(std::vector<Vertex>& v, float x0, float y0, float x1, float y1, Rgba col) {
  quad(v, {x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, col);
}

// A disk as one textured quad.
void disk_quad(std::vector<Vertex>& v, Vec2 c, float radius, Rgba col) {
  const float h = radius * kQuadScale;
  const float x0 = c.x - h, x1 = c.x + h, y0 = c.y - h, y1 = c.y + h;
  push(v, x0, y0, col, 0, 0); push(v, x1, y0, col, 1, 0); push(v, x1, y1, col, 1, 1);
  push(v, x0, y0, col, 0, 0); push(v, x1, y1, col, 1, 1); push(v, x0, y1, col, 0, 1);
}

// A thick segment: across its width it samples the texture's centre column,
// whose alpha profile is the disk's diameter, so both long sides are feathered.
void segment(std::vector<Vertex>& v, const Segment& s) {
  const float dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (!(len > 0)) return;
  const float h = 0.5f * s.width * kQuadScale;
  const float nx = -dy / len * h, ny = dx / len * h;
  const Rgba c = s.colour;
  push(v, s.a.x + nx, s.a.y + ny, c, 0.5f, 0); push(v, s.b.x + nx, s.b.y + ny, c, 0.5f, 0);
  push(v, s.b.x - nx, s.b.y - ny, c, 0.5f, 1);
  push(v, s.a.x + nx, s.a.y + ny, c, 0.5f, 0); push(v, s.b.x - nx, s.b.y - ny, c, 0.5f, 1);
  push(v, s.a.x - nx, s.a.y - ny, c, 0.5f, 1);
}

}  // namespace

GlRasteriser::GlRasteriser(OffscreenContext& ctx, int samples) : ctx_(ctx) {
  ctx_.make_current();
  setup_msaa(samples);
  setup_disk_texture();
}

GlRasteriser::~GlRasteriser() {
  ctx_.make_current();
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (rbo_) glDeleteRenderbuffers(1, &rbo_);
  if (disk_texture_) glDeleteTextures(1, &disk_texture_);
}

void GlRasteriser::setup_disk_texture() {
  std::vector<std::uint8_t> alpha(kTex * kTex);
  for (int y = 0; y < kTex; ++y)
    for (int x = 0; x < kTex; ++x) {
      const float dx = x + 0.5f - 0.5f * kTex, dy = y + 0.5f - 0.5f * kTex;
      const float a = std::clamp((kTexRadius - std::sqrt(dx * dx + dy * dy)) / kFeather + 0.5f, 0.0f, 1.0f);
      alpha[y * kTex + x] = static_cast<std::uint8_t>(std::lround(255 * a));
    }
  glGenTextures(1, &disk_texture_);
  glBindTexture(GL_TEXTURE_2D, disk_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, kTex, kTex, 0, GL_ALPHA, GL_UNSIGNED_BYTE, alpha.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);  // bilinear: half the fetches of trilinear, same look
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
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

void GlRasteriser::ring(Vec2 c, float r0, float r1, Rgba col) {
  // ~one segment per 2.5 px of perimeter.
  const int n = std::clamp(static_cast<int>(2 * M_PI * r1 / 2.5f), 12, 96);
  const auto& u = unit_circle(n);
  for (int k = 0; k < n; ++k)
    quad(verts_, {c.x + r0 * u[k].x, c.y + r0 * u[k].y}, {c.x + r1 * u[k].x, c.y + r1 * u[k].y},
         {c.x + r1 * u[k + 1].x, c.y + r1 * u[k + 1].y}, {c.x + r0 * u[k + 1].x, c.y + r0 * u[k + 1].y}, col);
}

const std::vector<Vec2>& GlRasteriser::unit_circle(int n) {
  if (static_cast<int>(circles_.size()) <= n) circles_.resize(n + 1);
  auto& c = circles_[n];
  if (c.empty()) {
    c.resize(n + 1);
    for (int k = 0; k <= n; ++k) {
      const double a = 2 * M_PI * k / n;
      c[k] = {static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))};
    }
  }
  return c;
}

void GlRasteriser::flush(bool textured) {
  if (verts_.empty()) return;
  // Texturing only where it shapes something: trilinear sampling of every
  // pixel of a large rect costs llvmpipe more than the rect itself.
  if (textured)
    glEnable(GL_TEXTURE_2D);
  else
    glDisable(GL_TEXTURE_2D);
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &verts_[0].x);
  glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &verts_[0].u);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &verts_[0].r);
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
    const float ow = d.outline.a ? std::min(d.outline_width, d.radius) : 0.0f;
    if (d.fill.a == 0) {
      if (ow > 0) ring(d.centre, d.radius - ow, d.radius, d.outline);  // hollow (voids): a real ring
      continue;
    }
    if (ow > 0 && d.fill.a == 255) {
      // Outline = a larger disk beneath the opaque fill.
      disk_quad(v, d.centre, d.radius, d.outline);
      disk_quad(v, d.centre, d.radius - ow, d.fill);
    } else {
      // Translucent fill (ghosts): the outline must not show through it.
      disk_quad(v, d.centre, d.radius - ow, d.fill);
      if (ow > 0) ring(d.centre, d.radius - ow, d.radius, d.outline);
    }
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
  glEnable(GL_BLEND);
  // Separate alpha factors keep the framebuffer opaque under translucent shapes.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (fbo_) glEnable(GL_MULTISAMPLE);
  glBindTexture(GL_TEXTURE_2D, disk_texture_);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);  // colour from the vertex, alpha × texture
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  glDisable(GL_SCISSOR_TEST);
  const Rgba bg = list.background;
  glClearColor(bg.r / 255.f, bg.g / 255.f, bg.b / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);

  draw_layer(list.column, H);
  draw_layer(list.detail, H);
  draw_layer(list.overview, H);
  if (list.has_colour_bar) draw_colour_bar(list.colour_bar);
  draw_layer(list.overlay, H);

  glDisable(GL_SCISSOR_TEST);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisable(GL_TEXTURE_2D);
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
