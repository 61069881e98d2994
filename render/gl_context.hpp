// An off-screen OpenGL context: the only thing the GL backend needs from the
// platform. Two implementations: OSMesa (osmesa_context.cpp, renders into a
// client buffer) and EGL surfaceless (egl_context.cpp, renders into its own
// FBO, returned by target_framebuffer()). OSMesa is gone from Mesa ≥ 25.1;
// EGL surfaceless is its replacement, and make_offscreen_context() falls
// back to it (offscreen_context.cpp).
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
// legacy GL 2 backend works). Throws GlError. Only when built with OSMesa.
std::unique_ptr<OffscreenContext> make_osmesa_context(int width, int height);

// An EGL surfaceless context (Mesa's EGL_PLATFORM_SURFACELESS_MESA, llvmpipe
// without a GPU), compatibility profile, with an RGBA8 FBO of the given size.
// Throws GlError. Only when built with EGL.
std::unique_ptr<OffscreenContext> make_egl_context(int width, int height);

// The preferred available context: OSMesa, else EGL; the environment variable
// GP_GL_CONTEXT=osmesa|egl forces one. Throws GlError.
std::unique_ptr<OffscreenContext> make_offscreen_context(int width, int height);

}  // namespace gp::render
