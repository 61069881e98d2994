// An off-screen OpenGL context: the only thing the GL backend needs from the
// platform. OSMesa implements it today (osmesa_context.cpp). OSMesa is gone
// from Mesa ≥ 25.1; an EGL surfaceless context (EGL_MESA_platform_surfaceless
// + eglCreateContext, rendering into its own FBO returned by
// target_framebuffer()) is the drop-in replacement: add egl_context.cpp and
// pick it in make_offscreen_context().
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace gp::render {

struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  // Makes the context current on the calling thread (cheap; call before drawing).
  virtual void make_current() = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // The framebuffer whose contents read_rgba() returns: 0 for a context with
  // its own default framebuffer (OSMesa), an FBO name for a surfaceless one.
  virtual unsigned target_framebuffer() const { return 0; }
  // Waits for drawing to finish and copies the image into `out`
  // (width·height·4 bytes, RGBA, TOP row first — flipped from GL's bottom-up).
  virtual void read_rgba(std::vector<std::uint8_t>& out) = 0;
  // "OSMesa 22.3.6, llvmpipe, OpenGL 4.5 (Compatibility Profile)" style, for logs.
  virtual std::string describe() const = 0;
};

// An OSMesa RGBA context of the given size (compatibility profile, so the
// legacy GL 2 backend works). Throws GlError.
std::unique_ptr<OffscreenContext> make_osmesa_context(int width, int height);

// The best available off-screen context (today: OSMesa). Throws GlError.
std::unique_ptr<OffscreenContext> make_offscreen_context(int width, int height);

}  // namespace gp::render
