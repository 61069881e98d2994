#include "offscreen_app.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <CLI/CLI.hpp>
#include <GL/gl.h>
#include <backends/imgui_impl_opengl2.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gl_backend.hpp"
#include "run/wall_clock.hpp"
#include "gl_context.hpp"
#include "image.hpp"
#include "input_driver.hpp"
#include "mp4_encoder.hpp"
#include "panel.hpp"
#include "png_writer.hpp"
#include "script.hpp"

namespace gp::ui {

namespace fs = std::filesystem;

CLI::App* add_ui_command(CLI::App& app, UiOptions& opt) {
  auto* cmd = app.add_subcommand("ui", "run the explorer panel off-screen, driven by a script of user actions (docs/ui.md)");
  cmd->add_option("--script", opt.script, "script file: select/set/click/frames/screenshot/record/expect, one per line")
      ->required();
  cmd->add_option("--out", opt.out_dir, "folder for relative screenshot and movie paths")->capture_default_str();
  cmd->add_option("--size", opt.size, "framebuffer size WxH")->capture_default_str();
  cmd->add_option("--panel-width", opt.panel_width, "pixels of the left side given to the panel")->capture_default_str();
  cmd->add_option("--msaa", opt.msaa, "multisampling of the column picture (1 = off, 4 = smooth but ~5x slower on llvmpipe)")
      ->capture_default_str();
  cmd->add_flag("--quiet", opt.quiet, "print nothing on success");
  return cmd;
}

namespace {

// Fails an action: carries "FILE:LINE: reason" up to run_ui_script.
struct ActionFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The rectangles of the last frame, beside each screenshot: tests look for
// the panel's and the column's pixels where the app says they are.
void write_layout(const fs::path& path, const Panel& panel, int w, int h, int panel_width) {
  nlohmann::json j;
  j["size"] = {w, h};
  j["panel"] = {0, 0, panel_width, h};
  j["column"] = {panel_width, 0, w, h};
  j["panel_background"] = {kPanelBackground[0], kPanelBackground[1], kPanelBackground[2]};
  nlohmann::json widgets = nlohmann::json::object();
  for (const auto& label : panel.widgets().labels()) {
    const WidgetRect* r = panel.widgets().find(label);
    widgets[label] = {{"rect", {r->min.x, r->min.y, r->max.x, r->max.y}}, {"kind", widget_kind_name(r->kind)}};
  }
  j["widgets"] = widgets;
  std::ofstream(path) << j.dump(1) << "\n";
}

class App {
 public:
  App(const UiOptions& opt, int w, int h) : opt_(opt), w_(w), h_(h) {
    ctx_ = render::make_offscreen_context(w, h);
    raster_ = std::make_unique<render::GlRasteriser>(*ctx_, opt.msaa);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini litter; the layout is fixed
    io.DisplaySize = ImVec2(float(w), float(h));
    io.DeltaTime = 1.0f / 60.0f;  // fixed: a script replays the same frames every time
    InputDriver::install_key_map(io);
    apply_style();
    ImGui_ImplOpenGL2_Init();
  }
  ~App() {
    ImGui_ImplOpenGL2_Shutdown();
    ImGui::DestroyContext();
  }

  void frame() {
    const auto t0 = WallClock::now();
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60.0f;
    driver_.feed(io, panel_.widgets());
    panel_.tick();
    ImGui_ImplOpenGL2_NewFrame();
    ImGui::NewFrame();
    draw_frame(panel_, *raster_, w_, h_, opt_.panel_width);
    if (movie_) {
      ctx_->read_rgba(pixels_);
      movie_->add_frame(pixels_.data());
    }
    ++frames_;
    const double dt = seconds_since(t0);
    wall_ += dt;
    // Frame rate shown in the panel's footer: from a running mean of the frame
    // time (not of 1/dt, which a few empty frames would blow up), so it does not flicker.
    dt_mean_ = dt_mean_ == 0 ? dt : 0.9 * dt_mean_ + 0.1 * dt;
    panel_.set_frame_rate(1.0 / dt_mean_);
  }

  fs::path out_path(const std::string& p) const {
    fs::path path(p);
    if (path.is_relative()) path = fs::path(opt_.out_dir) / path;
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    return path;
  }

  void run(const Script& script) {
    for (const Action& a : script.actions) {
      auto fail = [&](const std::string& why) { throw ActionFailure(script_location(script, a, why)); };
      switch (a.kind) {
        case ActionKind::Select:
        case ActionKind::Set:
        case ActionKind::Click: {
          if (frames_ == 0) frame();  // the registry needs one drawn frame
          if (a.kind == ActionKind::Select) driver_.select(a.label, a.value);
          if (a.kind == ActionKind::Set) driver_.set(a.label, a.value);
          if (a.kind == ActionKind::Click) driver_.click(a.label);
          int guard = 0;
          while (driver_.busy() && guard++ < 240) frame();
          if (!driver_.error().empty()) fail(driver_.error());
          if (driver_.busy()) fail("the input did not finish within 240 frames");
          // The input went through ImGui; check that the widget took it.
          if (a.kind == ActionKind::Select) {
            auto shown = panel_.widget_choice(a.label);
            if (shown && *shown != a.value)
              fail(fmt::format("\"{}\" shows \"{}\" after selecting \"{}\"", a.label, *shown, a.value));
          }
          if (a.kind == ActionKind::Set) {
            auto shown = panel_.widget_number(a.label);
            if (shown && !a.value_is_number) fail(fmt::format("\"{}\" takes a number, not \"{}\"", a.label, a.value));
            if (shown && std::fabs(*shown - a.number) > 1e-12 * std::max(1.0, std::fabs(a.number)))
              fail(fmt::format("\"{}\" holds {} after typing {} (the widget did not take the value)", a.label, *shown,
                               a.value));
          }
          break;
        }
        case ActionKind::Frames:
          for (int i = 0; i < a.frames; ++i) frame();
          break;
        case ActionKind::Screenshot: {
          if (frames_ == 0) frame();
          const fs::path path = out_path(a.value);
          render::RgbaImage img;
          img.width = w_;
          img.height = h_;
          ctx_->read_rgba(img.pixels);
          try {
            render::write_png(path, img);
          } catch (const std::exception& e) {
            fail(e.what());
          }
          fs::path layout = path;
          layout.replace_extension(".layout.json");
          write_layout(layout, panel_, w_, h_, opt_.panel_width);
          if (!opt_.quiet) std::printf("screenshot %s\n", path.string().c_str());
          break;
        }
        case ActionKind::RecordStart: {
          if (movie_) fail("already recording (record stop first)");
          try {
            movie_ = std::make_unique<render::Mp4Encoder>(out_path(a.value), w_, h_, render::Mp4Options{});
          } catch (const std::exception& e) {
            fail(e.what());
          }
          break;
        }
        case ActionKind::RecordStop: {
          if (!movie_) fail("not recording (record start FILE.mp4 first)");
          const long n = movie_->frames();
          const std::string p = movie_->path().string();
          try {
            movie_->finish();
          } catch (const std::exception& e) {
            fail(e.what());
          }
          movie_.reset();
          if (!opt_.quiet) std::printf("movie %s (%ld frames)\n", p.c_str(), n);
          break;
        }
        case ActionKind::Expect: {
          if (frames_ == 0) frame();
          auto r = panel_.readout(a.label);
          if (!r) {
            const std::string near = nearest_label(a.label, Panel::readout_labels());
            fail(near.empty() ? fmt::format("unknown readout \"{}\"", a.label)
                              : fmt::format("unknown readout \"{}\" (did you mean \"{}\"?)", a.label, near));
          }
          const std::string why = check_expectation(a, *r);
          if (!why.empty()) fail("expect failed: " + why);
          break;
        }
      }
    }
    if (movie_) movie_->finish();
  }

  long frames() const { return frames_; }
  double wall() const { return wall_; }
  std::string describe() const { return ctx_->describe(); }

 private:
  UiOptions opt_;
  int w_, h_;
  std::unique_ptr<render::OffscreenContext> ctx_;
  std::unique_ptr<render::GlRasteriser> raster_;
  Panel panel_;
  InputDriver driver_;
  std::unique_ptr<render::Mp4Encoder> movie_;
  std::vector<std::uint8_t> pixels_;
  long frames_ = 0;
  double wall_ = 0, dt_mean_ = 0;
};

}  // namespace

int run_ui_script(const UiOptions& opt) {
  int w = 0, h = 0;
  if (std::sscanf(opt.size.c_str(), "%dx%d", &w, &h) != 2 || w < 320 || h < 240 || w > 8192 || h > 8192 || w % 2 || h % 2) {
    std::fprintf(stderr, "grainpulse ui: --size must be WxH, even, at least 320x240 (got '%s')\n", opt.size.c_str());
    return 2;
  }
  if (opt.panel_width < 200 || opt.panel_width > w - 100) {
    std::fprintf(stderr, "grainpulse ui: --panel-width must be in [200, width − 100]\n");
    return 2;
  }
  Script script;
  try {
    script = load_script(opt.script);
  } catch (const ScriptError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  try {
    App app(opt, w, h);
    const auto t0 = WallClock::now();
    try {
      app.run(script);
    } catch (const ActionFailure& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
    const double wall = seconds_since(t0);
    if (!opt.quiet)
      std::printf("%s: %zu actions, %ld frames at %dx%d in %.2f s (%.1f frames/s; %s)\n", opt.script.c_str(),
                  script.actions.size(), app.frames(), w, h, wall, app.frames() / std::max(1e-9, app.wall()),
                  app.describe().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainpulse ui: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace gp::ui
