// Internal to build_draw_list: what part of the column the main view shows
// and how world coordinates map to its pixels, plus the resolved colour scales.
#pragma once

#include <algorithm>

#include "draw_list.hpp"
#include "layout.hpp"
#include "scales.hpp"

namespace gp::render::detail {

// Grains per row (2D: W) or layer (3D: W·B); 1 in 1D.
inline int layer_size(const ColumnSnapshot& s) { return s.width * std::max(1, s.breadth); }

// A 3D column is drawn cut open along the vertical plane y = box_breadth/2, seen from −y:
// only the slab of the two in-layer rows B/2 − 1 and B/2, which straddle that plane, projected
// orthographically onto x–z. Orthographic keeps z exact, so depth ticks, the zoom bands and the
// overview line up as in 2D. The slab is chosen by row index, not by current y, so a grain
// moving sideways never pops in or out of the picture.
inline bool cut_open(const ColumnSnapshot& s) { return s.breadth > 1; }
inline bool in_cut(const ColumnSnapshot& s, std::size_t i) {
  const int row = static_cast<int>(i % static_cast<std::size_t>(layer_size(s))) / s.width;
  return row == s.breadth / 2 - 1 || row == s.breadth / 2;
}
// Distance from the viewer along the line of sight (larger = farther): current y in 3D.
inline double view_distance(const ColumnSnapshot& s, std::size_t i) {
  return s.y.size() > i ? s.y[i] : static_cast<double>((i % static_cast<std::size_t>(layer_size(s))) / s.width);
}

// The rows of the main view's window.
struct WindowRows {
  double centre_depth = 0;  // rows below the surface, after clamping
  int shown = 0;            // rows that fit the panel's height (min(window_rows, rows))
  int row_lo = 0, row_hi = -1;  // rows to draw (inclusive), one extra each side for partial rows
};
// `wanted` rows centred on `depth` (NaN: the front, or the surface), clamped into the column.
WindowRows window_rows(const ColumnSnapshot& s, double depth, int wanted);
// The main view's window for these options.
WindowRows main_window(const ColumnSnapshot& s, const ViewOptions& opt);
// Rows of the close-up (0 = none) and its window, kept inside the main window.
int detail_row_count(const ViewOptions& opt, const WindowRows& main);
WindowRows detail_window(const ColumnSnapshot& s, const WindowRows& main, int rows);

// World (x, z) → pixel map of the main view.
struct ColumnFrame {
  WindowRows rows;
  double row_spacing = 1;   // world z per row near the window
  double x_centre = 0, z_centre = 0;  // world point at the panel centre
  double half_width = 0.5;  // world half-width shown
  double scale = 1;         // pixels per world unit
  Rect panel;
  bool periodic = false;    // 2D: draw periodic images across the x boundary

  double world_aspect() const { return 2 * half_width / (rows.shown * row_spacing); }
  Vec2 to_px(double x, double z) const {
    return {static_cast<float>(0.5 * (panel.x0 + panel.x1) + (x - x_centre) * scale),
            static_cast<float>(0.5 * (panel.y0 + panel.y1) - (z - z_centre) * scale)};
  }
  // Pixel y of a depth (rows below the surface), by the local row spacing.
  float depth_to_y(double depth) const {
    return static_cast<float>(0.5 * (panel.y0 + panel.y1) + (depth - rows.centre_depth) * row_spacing * scale);
  }
};
// World extents first (the layout needs the aspect ratio), then set_panel().
ColumnFrame column_frame(const ColumnSnapshot& s, const WindowRows& rows);
void set_panel(ColumnFrame& f, const Rect& panel);

struct FrameScales {
  ColourScale ke;       // grain KE → viridis
  ColourScale profile;  // row KE → viridis (overview)
  ColourScale force;    // total force → inferno
  ColourScale dynamic;  // dynamic force → diverging
};
FrameScales resolve_scales(const ColumnSnapshot& s, const ViewOptions& opt);

// Palette shared by the parts.
inline constexpr Rgba kBackground{12, 13, 18, 255};
inline constexpr Rgba kPanel{21, 23, 30, 255};
inline constexpr Rgba kText{228, 231, 240, 255};
inline constexpr Rgba kTextDim{140, 146, 162, 255};
inline constexpr Rgba kAccent{120, 200, 255, 255};
inline constexpr Rgba kFront{255, 110, 90, 255};

// The map a frame colours with (render.colour_map, or the colouring's own), and where a sequential
// use of it starts (inferno's darkest fifth vanishes on the background; colouring.hpp's table). The
// dynamic force's symmetric scale uses the whole map: its middle is zero.
inline ColourMapId frame_colour_map(const ViewOptions& opt) {
  return opt.colour_map.value_or(colouring_info(opt.colouring).map);
}
inline double frame_map_floor(const ViewOptions& opt) {
  return opt.colouring == Colouring::ForceDynamic ? 0.0 : colour_map_info(frame_colour_map(opt)).dark_floor;
}

// A panel caption, and a shorter one for when it doesn't fit.
struct Caption {
  const char* full;
  const char* brief;
};

// Grains and contacts of frame f into `layer`; frame, depth ticks and caption into out.overlay.
void draw_column(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& f,
                 const FrameScales& sc, const Layout& L, const Caption& caption, DrawLayer& layer, DrawList& out);
// Depth labels left of f's panel, at f's depths (also the profiles', which share the main view's rows).
void draw_depth_ticks(const ColumnFrame& f, const Layout& L, DrawList& out);
// Marks the rows of `inner` on the panel of `outer` (a band at depths
// [top, bottom]) and joins the band to inner's panel corners.
void draw_zoom_band(const Rect& band, const Rect& inner_panel, const Layout& L, DrawList& out);
void draw_overview(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& main,
                   const FrameScales& sc, const Layout& L, DrawList& out);
// Velocity, kinetic energy and dynamic contact force against depth over the main view's rows.
void draw_profiles(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& main, const Layout& L,
                   DrawList& out);
void draw_colour_bar(const ViewOptions& opt, const FrameScales& sc, const Layout& L, DrawList& out);
void draw_header(const ColumnSnapshot& s, const ViewOptions& opt, const Layout& L, DrawList& out);

}  // namespace gp::render::detail
