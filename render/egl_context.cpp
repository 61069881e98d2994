// OffscreenContext on EGL's surfaceless platform (EGL_MESA_platform_surfaceless):
// the successor of OSMesa (removed from Mesa ≥ 25.1). A surfaceless context has
// no default framebuffer, so it renders into its own FBO — which is what
// target_framebuffer() tells the rasteriser — and reads back with glReadPixels.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstring>

#include "gl_context.hpp"

namespace gp::render {
namespace {

class EglContext final : public OffscreenContext {
 public:
  EglContext(int w, int h) : w_(w), h_(h) {
    if (w <= 0 || h <= 0) throw GlError("EGL: image size must be positive");
    display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
      throw GlError("EGL: no surfaceless display (error " + hex(eglGetError()) + ")");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    // Compatibility profile: the rasteriser uses legacy GL 2 client arrays.
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                              EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext");
    make_current();
    glGenRenderbuffers(1, &rbo_);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("framebuffer incomplete");
  }

  ~EglContext() override { release(); }

  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("eglMakeCurrent");
  }
  int width() const override { return w_; }
  int height() const override { return h_; }
  unsigned target_framebuffer() const override { return fbo_; }

  void read_rgba(std::vector<std::uint8_t>& out) override {
    const std::size_t row = static_cast<std::size_t>(w_) * 4;
    bottom_up_.resize(row * h_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up_.data());
    out.resize(row * h_);
    for (int y = 0; y < h_; ++y)  // GL rows run bottom-up; images top-down
      std::memcpy(out.data() + row * y, bottom_up_.data() + row * (h_ - 1 - y), row);
  }

  std::string describe() const override {
    auto str = [](GLenum e) {
      const GLubyte* s = glGetString(e);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return std::string("EGL surfaceless, ") + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
  }

 private:
  static std::string hex(EGLint e) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(e));
    return buf;
  }
  [[noreturn]] void fail(const char* what) {
    const EGLint e = eglGetError();
    release();
    throw GlError(std::string("EGL: ") + what + " failed (error " + hex(e) + ")");
  }
  void release() {
    if (context_ != EGL_NO_CONTEXT) {
      if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
        if (fbo_) glDeleteFramebuffers(1, &fbo_);
        if (rbo_) glDeleteRenderbuffers(1, &rbo_);
      }
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
    }
    fbo_ = rbo_ = 0;
    // The display stays initialised: EGL displays are per-process singletons,
    // and terminating one would pull it from under other contexts.
  }

  int w_, h_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint fbo_ = 0, rbo_ = 0;
  std::vector<std::uint8_t> bottom_up_;
};

}  // namespace

std::unique_ptr<OffscreenContext> make_egl_context(int w, int h) { return std::make_unique<EglContext>(w, h); }

}  // namespace gp::render
