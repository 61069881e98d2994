// Where the panels of a frame go. Left to right, a zoom cascade:
//
//   [ticks][overview: whole column]  [ticks][main view: window_rows]  [ticks][close-up: front]
//   [ticks][profiles: v, KE, dynamic force over the main view's rows]  [colour bar][ticks][title]
//
// Each panel but the main view is there only when the view asks for it (render.panels).
// The overview marks the main view's window, the main view marks the
// close-up's rows, and faint connector lines join each band to the next
// panel. A two-line header (title; time, front depth, c, c/c0) runs across
// the top, with a caption line above the panels. Column views keep the
// column's true aspect ratio (round grains), so their widths follow from the
// rows they show; the overview takes the remaining width.
#pragma once

#include "draw_list.hpp"

namespace gp::render {

struct Layout {
  float unit = 1;   // text scale: pixels per font unit
  float pad = 4;    // outer margin
  float tick_label_width = 0;  // room left of a panel for its depth labels
  float gap = 0;               // between panels
  Rect header;      // empty when text is off
  Rect overview;    // empty when the overview is off
  Rect column;      // main view panel
  Rect detail;      // close-up panel; empty when off
  Rect profiles;    // the profiles' three plots side by side, the main view's height; empty when off
  Rect colour_bar;  // the gradient; empty when off
  float caption_y = 0;  // top of the caption line above the panels
};

// Aspect ratios (world width / height) of the main view and the close-up (0 = no close-up).
Layout compute_layout(const ViewOptions& opt, double main_aspect, double detail_aspect);

}  // namespace gp::render
