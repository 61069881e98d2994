// make_offscreen_context: picks the off-screen GL platform.
//
// Both backends are compiled in when their libraries were found
// (GP_HAVE_OSMESA, GP_HAVE_EGL). OSMesa is preferred while it exists, EGL
// surfaceless is the fallback (and the only choice on Mesa ≥ 25.1);
// GP_GL_CONTEXT=egl or =osmesa in the environment forces one.
#include <cstdlib>
#include <string>

#include "gl_context.hpp"

namespace gp::render {

std::unique_ptr<OffscreenContext> make_offscreen_context(int w, int h) {
  const char* env = std::getenv("GP_GL_CONTEXT");
  const std::string want = env ? env : "";
#if GP_HAVE_EGL
  if (want == "egl") return make_egl_context(w, h);
#endif
#if GP_HAVE_OSMESA
  if (want.empty() || want == "osmesa") return make_osmesa_context(w, h);
#endif
#if GP_HAVE_EGL
  if (want.empty()) return make_egl_context(w, h);
#endif
  throw GlError("no off-screen GL context available" + (want.empty() ? std::string() : " for GP_GL_CONTEXT=" + want) +
                " (built with" + (GP_HAVE_OSMESA ? " OSMesa" : "") + (GP_HAVE_EGL ? " EGL" : "") + ")");
}

}  // namespace gp::render
