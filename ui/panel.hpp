// The explorer panel: Dear ImGui widgets that edit a gp::Scene, the buttons
// that drive a gp::Simulation built from it (the same code path as
// `grainpulse run`), live readouts, a log–log c(z) plot, and the column
// picture drawn beside it by the renderer's draw list.
//
// The panel never trusts its own widgets: every change is turned into TOML
// and re-parsed by gp::parse_scene, so the panel refuses exactly what a scene
// file would, with the same message (shown in red).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "input_driver.hpp"
#include "run/simulation.hpp"
#include <iterator>

#include "scene/scene.hpp"
#include "script.hpp"

namespace gp::render {
class GlRasteriser;
}

namespace gp::ui {

// The "Column type" choices: a kind of column (column.dimension) and which defects it gets.
enum class ColumnDefects { None, Voids, Masses };
struct ColumnType {
  const char* label;
  int dimension;
  ColumnDefects defects;
};
inline constexpr ColumnType kColumnTypeTable[] = {
    {"1D pristine", 1, ColumnDefects::None},     {"2D pristine", 2, ColumnDefects::None},
    {"2D with voids", 2, ColumnDefects::Voids},  {"2D with mass defects", 2, ColumnDefects::Masses},
    {"3D pristine", 3, ColumnDefects::None},     {"3D with voids", 3, ColumnDefects::Voids},
    {"3D with mass defects", 3, ColumnDefects::Masses}};
inline constexpr const char* kColumnTypes[] = {kColumnTypeTable[0].label, kColumnTypeTable[1].label, kColumnTypeTable[2].label,
                                               kColumnTypeTable[3].label, kColumnTypeTable[4].label, kColumnTypeTable[5].label,
                                               kColumnTypeTable[6].label};
static_assert(std::size(kColumnTypes) == std::size(kColumnTypeTable));
inline constexpr const char* kStackings[] = {"fcc", "hcp"};
inline constexpr const char* kMethods[] = {"verlet", "gear3"};

// What the widgets edit (units as shown: percentages for the fractions).
struct PanelSettings {
  int column_type = 1;      // index into kColumnTypes
  int width = 8;            // W, grains per row along x (2D, 3D)
  int breadth = 8;          // B, rows along y per layer (3D)
  int stacking = 0;         // index into kStackings (3D)
  int height = 1000;        // H, layers (3D), rows (2D) or grains (1D), including the fixed bottom
  double n = 2.5;           // V(δ) = a δ^n
  double a = 1e4;
  double v_impact = 0.01;
  double void_percent = 5.0;     // ε in %, "… with voids"
  double mass_ratio = 2.0;       // "… with mass defects"
  double defect_percent = 10.0;  // % of grains that are defects
  int method = 0;           // index into kMethods
  double dt = 0.0;          // 0 = auto
  int colouring = 0;        // index into gp::kColourings (scene/colouring.hpp; view only: no rebuild)
  int steps_per_frame = 60; // simulation steps per drawn frame (view only)

  bool operator==(const PanelSettings&) const = default;
  // Whether two settings build the same column (the view-only fields aside).
  bool same_column(const PanelSettings& o) const;
};

inline constexpr double kMaxPanelGrains = 4e6;

// The scene the settings describe, validated by gp::parse_scene(scene_to_toml(...), "panel").
// Throws gp::SceneError naming the key.
Scene scene_from_settings(const PanelSettings& s);

// The column type a built simulation actually has (from its scene and model).
std::string column_type_of(const Simulation& sim);

// The panel's look. The window background is opaque so screenshots show
// exactly kPanelBackground where the panel stands (the tests check it).
inline constexpr unsigned char kPanelBackground[3] = {30, 33, 41};
void apply_style();

class Panel;
// One frame of panel + column, after ImGui::NewFrame(): the panel window on
// the left panel_width pixels, the renderer's column picture on the rest.
void draw_frame(Panel& panel, render::GlRasteriser& raster, int fb_w, int fb_h, int panel_width);

class Panel {
 public:
  Panel();
  ~Panel();

  // Once per frame before drawing: advances a running simulation by steps_per_frame.
  void tick();
  // The ImGui window, at pos/size in framebuffer pixels (call between NewFrame and Render).
  void draw(ImVec2 pos, ImVec2 size);
  // The column picture: the renderer's draw list for sim.snapshot(), built for
  // the region (x, y, w, h) and rasterised into the whole fb_w × fb_h framebuffer
  // (it clears the framebuffer, so call it before rendering ImGui's draw data).
  void draw_column(render::GlRasteriser& raster, int fb_w, int fb_h, int x, int y, int w, int h);

  WidgetRegistry& widgets() { return widgets_; }
  const WidgetRegistry& widgets() const { return widgets_; }
  const PanelSettings& settings() const { return settings_; }
  const Simulation* simulation() const { return sim_.get(); }
  const std::string& error() const;   // the red message ("" when none)
  std::string status() const;         // none | paused | running | completed | failed

  // What `expect "LABEL"` reads. Simulation labels read the simulation
  // (its scene, model and observers), never the widgets; nullopt = no such label.
  std::optional<Readout> readout(const std::string& label) const;
  static const std::vector<std::string>& readout_labels();

  // What a widget shows now, so a script can tell that its input took (read
  // only: scripts change widgets through input, never through these).
  std::optional<double> widget_number(const std::string& label) const;
  std::optional<std::string> widget_choice(const std::string& label) const;

  void set_frame_rate(double fps) { fps_ = fps; }  // shown in the footer

 private:
  void validate();
  bool build();  // sim_ from the validated scene; false (and run_error_) on refusal
  void on_run();
  void on_step();
  void on_reset();
  void advance(std::int64_t steps);
  void refresh_observables();
  void draw_controls();
  void draw_readouts();
  void draw_plot(ImVec2 size);

  PanelSettings settings_;
  PanelSettings validated_{};   // settings last validated
  bool validated_once_ = false;
  std::optional<Scene> scene_;  // the valid scene for settings_ (empty when invalid)
  std::string scene_error_;     // why settings_ are invalid

  std::unique_ptr<Simulation> sim_;
  PanelSettings built_;         // settings sim_ was built from
  bool running_ = false;
  std::string run_error_;       // refusal or numerical failure of the last build/run

  // Cached per frame from the simulation.
  std::vector<SpeedPoint> profile_;
  std::vector<std::pair<double, double>> c0_curve_;
  PowerLawFit fit_;
  std::int64_t observed_step_ = -1;
  bool snapshot_stale_ = true;

  WidgetRegistry widgets_;
  double fps_ = 0;

  struct ColumnCache;
  std::unique_ptr<ColumnCache> column_;  // snapshot + draw list, reused across frames
};

}  // namespace gp::ui
