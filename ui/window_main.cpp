// grainpulse-window: the explorer panel in a real window (GLFW + libGL), with
// the same panel and renderer as the off-screen `grainpulse ui`.
//
//   grainpulse-window [--size WxH] [--frames N] [--screenshot FILE.png] [--msaa N] [--run]
//
// --frames N closes the window after N frames (the ctest smoke test runs it
// under xvfb-run); --screenshot saves the last frame; --run clicks "Run"
// through the same scripted input path as `grainpulse ui` (after the GLFW
// backend has written the real mouse state, so the script's input wins).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>

#include "gl_backend.hpp"
#include "gl_context.hpp"
#include "image.hpp"
#include "input_driver.hpp"
#include "panel.hpp"
#include "png_writer.hpp"

namespace {

// The window's default framebuffer, seen by the rasteriser as its context.
class WindowContext final : public gp::render::OffscreenContext {
 public:
  WindowContext(GLFWwindow* w, int width, int height) : win_(w), w_(width), h_(height) {}
  void make_current() override { glfwMakeContextCurrent(win_); }
  int width() const override { return w_; }
  int height() const override { return h_; }
  void read_rgba(std::vector<std::uint8_t>& out) override {
    glFinish();
    std::vector<std::uint8_t> up(static_cast<std::size_t>(w_) * h_ * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, up.data());
    const std::size_t row = static_cast<std::size_t>(w_) * 4;
    out.resize(up.size());
    for (int y = 0; y < h_; ++y) std::memcpy(out.data() + row * y, up.data() + row * (h_ - 1 - y), row);
  }
  std::string describe() const override {
    const GLubyte* r = glGetString(GL_RENDERER);
    return std::string("GLFW window, ") + (r ? reinterpret_cast<const char*>(r) : "?");
  }

 private:
  GLFWwindow* win_;
  int w_, h_;
};

void usage() { std::fprintf(stderr, "usage: grainpulse-window [--size WxH] [--frames N] [--screenshot FILE.png] [--msaa N] [--run]\n"); }

}  // namespace

int main(int argc, char** argv) {
  int width = 1280, height = 800, panel_width = 420;
  int msaa = 4;  // a real display has a GPU; under Xvfb (llvmpipe) pass --msaa 1 for speed
  long max_frames = -1;
  std::string screenshot;
  bool click_run = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--frames" && has_value) {
      max_frames = std::atol(argv[++i]);
    } else if (a == "--size" && has_value) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 640 || height < 400) {
        usage();
        return 2;
      }
    } else if (a == "--run") {
      click_run = true;
    } else if (a == "--msaa" && has_value) {
      msaa = std::atoi(argv[++i]);
    } else if (a == "--screenshot" && has_value) {
      screenshot = argv[++i];
    } else {
      usage();
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }

  if (!glfwInit()) {
    std::fprintf(stderr, "grainpulse-window: no display (GLFW could not start); use `grainpulse ui --script` off-screen\n");
    return 3;
  }
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);  // the rasteriser's buffers are sized once
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  GLFWwindow* win = glfwCreateWindow(width, height, "grainpulse explorer", nullptr, nullptr);
  if (!win) {
    std::fprintf(stderr, "grainpulse-window: could not open a %dx%d OpenGL window\n", width, height);
    glfwTerminate();
    return 3;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(max_frames >= 0 ? 0 : 1);  // a smoke test need not wait for vsync
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(win, &fb_w, &fb_h);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  gp::ui::apply_style();
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL2_Init();

  int rc = 0;
  {
    WindowContext ctx(win, fb_w, fb_h);
    gp::render::GlRasteriser raster(ctx, msaa);
    gp::ui::Panel panel;
    gp::ui::InputDriver driver;
    if (click_run) driver.click("Run");
    long frames = 0;
    double t_last = glfwGetTime(), dt_mean = 0;
    const int pw = std::min(panel_width * fb_w / width, fb_w - 100);
    try {
      while (!glfwWindowShouldClose(win) && (max_frames < 0 || frames < max_frames)) {
        glfwPollEvents();
        panel.tick();
        ImGui_ImplOpenGL2_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        if (frames > 0 && driver.busy()) driver.feed(ImGui::GetIO(), panel.widgets());
        if (!driver.error().empty()) throw std::runtime_error(driver.error());
        ImGui::NewFrame();
        gp::ui::draw_frame(panel, raster, fb_w, fb_h, pw);
        ++frames;
        if (!screenshot.empty() && frames == max_frames) {
          gp::render::RgbaImage img;
          img.width = fb_w;
          img.height = fb_h;
          ctx.read_rgba(img.pixels);
          gp::render::write_png(screenshot, img);
        }
        glfwSwapBuffers(win);
        const double t = glfwGetTime();
        dt_mean = dt_mean == 0 ? t - t_last : 0.9 * dt_mean + 0.1 * (t - t_last);
        panel.set_frame_rate(1.0 / std::max(1e-6, dt_mean));
        t_last = t;
      }
      std::printf("grainpulse-window: %ld frames (%s)\n", frames, ctx.describe().c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "grainpulse-window: %s\n", e.what());
      rc = 1;
    }
  }
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  return rc;
}
