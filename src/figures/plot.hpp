// A small declarative layer over PLplot (pngcairo driver) for the paper's
// figures: panels with linear or log axes (PLplot draws the ticks and the
// 10^k labels), line and marker series, legends, notes, and disc pictures
// of columns. Figures are described as data and rendered by save_png(),
// which writes through a temporary file and renames it into place.
//
// PLplot keeps global state: render figures from one thread at a time
// (save_png() takes a lock).
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace gp::plot {

enum class Style { Line, Markers, LineMarkers };

// Colours by index into a fixed palette (colour-blind friendly, Okabe–Ito).
enum Colour { Black = 1, Orange, SkyBlue, Green, Yellow, Blue, Vermilion, Purple, Grey };
Colour nth_colour(int i);  // cycles through the non-black colours

struct Series {
  std::string label;            // "" = not in the legend
  std::vector<double> x, y;     // data units (log axes take positive values)
  Style style = Style::Line;
  Colour colour = Black;
  int line_style = 1;           // PLplot pllsty: 1 solid, 2 short dashes, 3 long dashes, 4 long-short
  double line_width = 2.0;
  std::string marker = "●";     // UTF-8 glyph drawn at each point for Markers styles
  double marker_scale = 0.7;
  std::vector<double> y_err;    // optional: vertical error bars y ± y_err (same length as y; empty = none)
};

// Filled discs (grain pictures); x, y, radius in data units, colour per disc.
struct Discs {
  std::vector<double> x, y, r;
  std::vector<Colour> fill;
  std::vector<bool> outline_only;  // draw only the outline (voids)
};

struct Panel {
  // Viewport in normalised page coordinates (0..1).
  double vx0 = 0.12, vx1 = 0.95, vy0 = 0.12, vy1 = 0.90;
  std::string xlabel, ylabel, title;
  bool logx = false, logy = false;
  bool equal_aspect = false;    // keep 1:1 data aspect (pictures)
  double xmin = NAN, xmax = NAN, ymin = NAN, ymax = NAN;  // NaN = from the data (with a margin)
  // Extra room above / below the data (fractions of its y range, in axis units) where the
  // legend or notes go, so they never hide points. Only where ymax / ymin come from the data.
  double room_top = 0, room_bottom = 0;
  std::vector<Series> series;
  std::vector<Discs> discs;
  std::vector<std::string> notes;   // text lines, top-left or where legend_at is not
  enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight } legend_at = Corner::TopLeft, notes_at = Corner::BottomRight;
  double text_scale = 1.0;
  bool axes = true;             // false: a bare picture
};

struct Figure {
  int width = 1100, height = 800;  // pixels
  std::vector<Panel> panels;
  std::string caption;             // drawn at the bottom of the page ("" = none; '\n' separates lines)
};

// Renders to PNG (pngcairo). Throws std::runtime_error naming the path on failure.
void save_png(const Figure& f, const std::filesystem::path& path);

}  // namespace gp::plot
