// OffscreenContext on OSMesa (Mesa's software off-screen GL, llvmpipe here).
// llvmpipe renders into its own resource and OSMesa copies that into a client
// buffer we own when drawing finishes. Asking OSMesa for top-first rows
// (OSMESA_Y_UP = 0) lets that one copy do the flip, and read_rgba() then
// hands the finished buffer over by swapping instead of copying it again.
#include <GL/osmesa.h>


#include "gl_context.hpp"

namespace gp::render {
namespace {

class OsMesaContext final : public OffscreenContext {
 public:
  OsMesaContext(int w, int h) : w_(w), h_(h) {
    if (w <= 0 || h <= 0) throw GlError("OSMesa: image size must be positive");
    buffer_.resize(static_cast<std::size_t>(w) * h * 4);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw GlError("OSMesa: could not create a context");
    int max_w = 0, max_h = 0;
    const bool current = OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w_, h_);
    if (current) {
      OSMesaPixelStore(OSMESA_Y_UP, 0);
      OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
      OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
    }
    if (!current || w > max_w || h > max_h) {
      OSMesaDestroyContext(ctx_);  // the destructor won't run for a throwing constructor
      throw GlError(!current ? std::string("OSMesa: OSMesaMakeCurrent failed")
                             : "OSMesa: " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the maximum " +
                                   std::to_string(max_w) + "x" + std::to_string(max_h));
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }

  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w_, h_))
      throw GlError("OSMesa: OSMesaMakeCurrent failed");
  }
  int width() const override { return w_; }
  int height() const override { return h_; }

  void read_rgba(std::vector<std::uint8_t>& out) override {
    glFinish();  // OSMesa's buffer is complete once GL has finished
    out.resize(buffer_.size());
    std::swap(out, buffer_);  // the caller's old image becomes the next frame's buffer
    make_current();
  }

  std::string describe() const override {
    auto str = [](GLenum e) {
      const GLubyte* s = glGetString(e);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "OSMesa " + std::to_string(OSMESA_MAJOR_VERSION) + "." + std::to_string(OSMESA_MINOR_VERSION) +
           ", " + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
  }

 private:
  int w_, h_;
  std::vector<std::uint8_t> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<OffscreenContext> make_osmesa_context(int w, int h) {
  return std::make_unique<OsMesaContext>(w, h);
}

}  // namespace gp::render
