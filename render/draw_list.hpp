// The draw list: a frame as plain shapes in pixel coordinates, built from a
// ColumnSnapshot without any GL. Everything the picture shows is decided here
// (what is visible, colours, widths, labels); the GL backend only rasterises.
// That split keeps the interesting logic unit-testable and lets another
// backend (EGL, a UI widget, SVG) draw the same list.
//
// Coordinates: pixels, origin at the TOP-left corner, y growing downwards,
// like an image. (The GL backend maps this onto GL's bottom-up framebuffer.)
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "observers/snapshot.hpp"
#include "scene/scene.hpp"

namespace gp::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

struct Vec2 {
  float x = 0, y = 0;
};

struct Rect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // x0 ≤ x1, y0 ≤ y1
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  bool empty() const { return !(x1 > x0 && y1 > y0); }
};

// A grain (or its void/ghost). fill.a == 0 means hollow (only the outline).
struct Disk {
  Vec2 centre;
  float radius = 0;
  Rgba fill;
  Rgba outline;
  float outline_width = 0;  // pixels, drawn inside the radius; 0 = none
  int grain = -1;           // grain index in the snapshot (-1: not a grain)
  bool ghost = false;       // periodic image of a grain beyond the x boundary
  bool sphere = false;      // fill shaded as a lit sphere (3D grains); flat otherwise
};

// A contact (force-chain link) or any line.
struct Segment {
  Vec2 a, b;
  float width = 1;  // pixels
  Rgba colour;
  int contact = -1;  // contact index in the snapshot (-1: decoration)
};

struct RectItem {
  Rect rect;
  Rgba fill;              // fill.a == 0: not filled
  Rgba outline;
  float outline_width = 0;
};

enum class Align { Left, Centre, Right };

// stb_easy_font text: `scale` pixels per font unit (glyphs are 8 units tall,
// 12 per line). pos is the top-left (Left), top-centre or top-right corner.
// A vertical item is rotated 90° counter-clockwise about pos (reads bottom →
// top); alignment then applies along the rotated baseline.
struct TextItem {
  Vec2 pos;
  std::string text;
  Rgba colour;
  float scale = 1;
  Align align = Align::Left;
  bool vertical = false;
};

// Shapes sharing one clip rectangle, drawn in this order: rects, disks,
// segments, texts (so force chains lie on the grains, labels on top).
struct DrawLayer {
  Rect clip;  // empty = no clipping
  std::vector<RectItem> rects;
  std::vector<Disk> disks;
  std::vector<Segment> segments;
  std::vector<TextItem> texts;
  void clear();
};

struct ColourBarTick {
  float t;            // 0 = bottom of the bar, 1 = top
  std::string label;
};

// The colour bar's gradient; its ticks and labels are also emitted as
// segments/texts in the overlay layer, listed here for tests and other backends.
struct ColourBar {
  Rect rect;                  // the gradient's rectangle (vertical bar)
  std::vector<Rgba> stops;    // evenly spaced colours, bottom → top
  std::vector<ColourBarTick> ticks;
  std::string title;
};

// One plot of the profiles panel: a quantity against depth over the main view's rows. Its curve is
// also emitted as segments in the profiles layer, listed here for tests and other backends.
struct ProfilePlot {
  std::string quantity;      // "velocity", "kinetic energy", "dynamic force"
  Rect rect;                 // the plot's rectangle; depth runs down it as in the main view
  float zero_x = 0;          // pixel x of the value 0
  double full_scale = 0;     // the value drawn at the rect's right edge (|value| for signed ones)
  std::vector<Vec2> curve;   // one point per row (per contact for the force), top to bottom
};

struct DrawList {
  int width = 0, height = 0;
  Rgba background;
  DrawLayer column;    // the main view (clipped to its panel)
  DrawLayer detail;    // the close-up around the front (clipped to its panel)
  DrawLayer overview;  // the whole-column profile (clipped to its panel)
  DrawLayer profiles;  // velocity, kinetic energy and dynamic force against depth (clipped to their panel)
  std::vector<ProfilePlot> profile_plots;
  bool has_colour_bar = false;
  ColourBar colour_bar;
  DrawLayer overlay;   // frames, ticks, labels (unclipped), drawn last
  void clear();
};

// A value range; NaN ends mean "choose automatically from the snapshot".
struct Range {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
  bool automatic() const { return !(hi > lo); }
};

struct ViewOptions {
  int width = 1280, height = 720;
  Colouring colouring = Colouring::Kinetic;
  int window_rows = 120;  // rows shown in the main view
  // Rows of the close-up panel around the front: 0 = window_rows / zoom (auto
  // zoom: window_rows / 5, 8…40), < 0 = no close-up.
  int detail_rows = 0;
  double zoom = 0;  // the close-up's magnification over the main view; 0 = auto
  // Depth (rows below the surface) at the centre of the main view. NaN: centre
  // on the snapshot's front depth. (A Camera supplies smoothed values in movies.)
  double camera_depth = std::numeric_limits<double>::quiet_NaN();

  Range ke_log10;            // grain kinetic energy, log10; auto: [max − ke_decades, max]
  double ke_decades = 6;
  Range profile_log10;       // per-row KE in the overview, log10; auto: [max − profile_decades, max]
  double profile_decades = 8;
  double force_max = std::numeric_limits<double>::quiet_NaN();    // total force at full width/colour; auto: max in window
  double dynamic_max = std::numeric_limits<double>::quiet_NaN();  // |dynamic force| at full scale; auto: max in window

  std::string colour_range;  // named on the colour bar ("whole run", "each frame", "fixed"); "" = not named

  std::optional<ColourMapId> colour_map;  // empty: the colouring's own (colouring.hpp)

  bool show_overview = true;
  bool show_profiles = false;  // velocity, kinetic energy, dynamic force against depth, right of the close-up
  bool show_colour_bar = true;
  bool show_text = true;
  std::string title;  // first header line (e.g. scene file name); "" = a generic one
};

// What the automatic ranges would be for this snapshot and view: the CLI's
// frame renderer feeds these through PeakTrackers so colours don't flicker.
struct SceneScales {
  double ke_max = 0;        // largest grain kinetic energy in the column
  double row_ke_max = 0;    // largest per-row kinetic energy
  double force_max = 0;     // largest total contact force inside the window
  double dynamic_max = 0;   // largest |dynamic force| inside the window
};
SceneScales measure_scales(const ColumnSnapshot& snap, const ViewOptions& opt);

// Turns a snapshot into shapes. The second form reuses `out`'s storage
// (call it every frame to avoid re-allocating).
DrawList build_draw_list(const ColumnSnapshot& snap, const ViewOptions& opt);
void build_draw_list(const ColumnSnapshot& snap, const ViewOptions& opt, DrawList& out);

// Kinetic energy ½ m v² of grain i (vy only in 3D; adding its 0 leaves 1D/2D values bit-identical).
inline double kinetic_energy(const ColumnSnapshot& s, int i) {
  const double vx = s.vx.empty() ? 0.0 : s.vx[i];
  const double vy = s.vy.empty() ? 0.0 : s.vy[i];
  const double m = s.mass.empty() ? s.pristine_mass : s.mass[i];
  return 0.5 * m * (vx * vx + vy * vy + s.vz[i] * s.vz[i]);
}

}  // namespace gp::render
