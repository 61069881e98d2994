// The profiles panel: three plots against depth over the main view's rows — the
// grains' downward velocity, their kinetic energy, and the dynamic contact force
// (force minus its ground-state value) — with the pulse front marked across them.
// Depth runs down each plot exactly as in the main view (its ColumnFrame maps
// both), so a peak sits level with the grains that carry it. In 1D a row is a
// grain; in 2D/3D a row's (layer's) grains are averaged (velocity) or summed
// (kinetic energy), and the contacts between two rows averaged.
#include <algorithm>
#include <cmath>
#include <vector>

#include "frame_geometry.hpp"
#include "text.hpp"

namespace gp::render::detail {
namespace {

struct Quantity {
  const char* name;   // ProfilePlot::quantity and the caption
  const char* brief;  // caption where the plot is narrow
  bool signed_values; // zero in the middle (else at the left edge)
  Rgba colour;
};

constexpr Quantity kQuantities[] = {
    {"velocity", "v", true, {120, 200, 255, 255}},
    {"kinetic energy", "KE", false, {250, 215, 80, 255}},
    {"dynamic force", "F dyn", true, {255, 140, 70, 255}},
};

// Values at depths (rows below the surface), top to bottom.
struct Series {
  std::vector<double> depth, value;
};

// Per row of the window: mean downward velocity and summed kinetic energy of the row's grains.
void row_series(const ColumnSnapshot& s, const WindowRows& w, Series& velocity, Series& energy) {
  const int per = layer_size(s);
  for (int r = w.row_hi; r >= w.row_lo; --r) {  // top (shallow) first
    double v = 0, ke = 0;
    int n = 0;
    for (int c = 0; c < per; ++c) {
      const int i = r * per + c;
      if (!s.present.empty() && !s.present[i]) continue;
      v -= s.vz[i];  // vz is upward: the pulse moves grains down
      ke += kinetic_energy(s, i);
      ++n;
    }
    const double depth = s.rows - 1 - r;
    velocity.depth.push_back(depth);
    velocity.value.push_back(n > 0 ? v / n : 0.0);
    energy.depth.push_back(depth);
    energy.value.push_back(ke);
  }
}

// Mean dynamic force of the contacts between each pair of adjacent rows, at the depth midway between
// them: the contacts that carry the load down the column (in 2D/3D the in-row ones, sideways, would
// interleave the opposite sign).
void contact_series(const ColumnSnapshot& s, const WindowRows& w, Series& force) {
  if (s.force_dynamic.size() != s.ca.size()) return;  // a snapshot taken without forces
  const int per = layer_size(s);
  const int slots = 2 * (w.row_hi - w.row_lo) + 1;
  std::vector<double> sum(slots, 0.0);
  std::vector<int> count(slots, 0);
  for (std::size_t k = 0; k < s.ca.size(); ++k) {
    const int ra = s.ca[k] / per, rb = s.cb[k] / per;
    if (ra == rb || std::min(ra, rb) < w.row_lo || std::max(ra, rb) > w.row_hi) continue;
    const int slot = 2 * w.row_hi - ra - rb;  // 0 = the window's top row
    sum[slot] += s.force_dynamic[k];
    ++count[slot];
  }
  for (int slot = 0; slot < slots; ++slot) {
    if (count[slot] == 0) continue;
    force.depth.push_back(s.rows - 1 - w.row_hi + 0.5 * slot);
    force.value.push_back(sum[slot] / count[slot]);
  }
}

void draw_plot(const Quantity& q, const Series& series, const ColumnFrame& main, const Rect& rect, const ViewOptions& opt,
               const Layout& L, DrawList& out) {
  const float u = L.unit;
  DrawLayer& layer = out.profiles;
  layer.rects.push_back({rect, kPanel, {}, 0});
  double full = 0;
  for (double v : series.value) full = std::max(full, std::fabs(v));
  if (!(full > 0)) full = 1;  // at rest: a flat line at zero

  ProfilePlot plot;
  plot.quantity = q.name;
  plot.rect = rect;
  plot.full_scale = full;
  const float inset = 2 * u;  // keep the curve's extremes off the frame
  const float x0 = rect.x0 + inset, x1 = rect.x1 - inset;
  plot.zero_x = q.signed_values ? 0.5f * (x0 + x1) : x0;
  const float half = q.signed_values ? 0.5f * (x1 - x0) : x1 - x0;
  layer.rects.push_back({{plot.zero_x, rect.y0, plot.zero_x + std::max(1.0f, 0.5f * u), rect.y1}, {44, 48, 60, 255}, {}, 0});
  for (std::size_t i = 0; i < series.value.size(); ++i)
    plot.curve.push_back({plot.zero_x + static_cast<float>(series.value[i] / full) * half,
                          main.depth_to_y(series.depth[i])});
  const float width = std::max(1.0f, 0.75f * u);
  for (std::size_t i = 1; i < plot.curve.size(); ++i) layer.segments.push_back({plot.curve[i - 1], plot.curve[i], width, q.colour});

  out.overlay.rects.push_back({rect, {0, 0, 0, 0}, {70, 76, 92, 255}, std::max(1.0f, 0.5f * u)});
  if (opt.show_text) {  // the full scale in the caption, as long as there is room for it
    const std::string max = format_number(full, 2), name = q.name, brief = q.brief;
    std::string caption =
        fit_text({name + ", max " + max, brief + " max " + max, brief + " " + max, brief}, rect.width(), u);
    if (!caption.empty()) out.overlay.texts.push_back({{rect.x0, L.caption_y}, std::move(caption), kTextDim, u, Align::Left});
  }
  out.profile_plots.push_back(std::move(plot));
}

}  // namespace

void draw_profiles(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& main, const Layout& L,
                   DrawList& out) {
  const Rect P = L.profiles;
  if (P.empty() || s.rows <= 0 || s.vz.size() < static_cast<std::size_t>(s.rows) * layer_size(s)) return;
  const float u = L.unit;
  out.profiles.clip = P;
  Series series[3];
  row_series(s, main.rows, series[0], series[1]);
  contact_series(s, main.rows, series[2]);
  const float gap = std::round(4 * u);
  const float w = (P.width() - 2 * gap) / 3;
  for (int k = 0; k < 3; ++k) {
    const float x = P.x0 + k * (w + gap);
    draw_plot(kQuantities[k], series[k], main, {x, P.y0, x + w, P.y1}, opt, L, out);
  }
  // The front across all three, and the depths on the left as in the main view.
  if (std::isfinite(s.front_depth)) {
    const float y = main.depth_to_y(s.front_depth);
    if (y >= P.y0 && y <= P.y1) {
      out.profiles.segments.push_back({{P.x0, y}, {P.x1, y}, std::max(1.0f, 0.5f * u), kFront});
      if (opt.show_text) out.profiles.texts.push_back({{P.x1 - 2 * u, y - line_height(u)}, "front", kFront, u, Align::Right});
    }
  }
  if (opt.show_text) {
    ColumnFrame ticks = main;
    ticks.panel.x0 = P.x0;
    ticks.panel.x1 = P.x1;
    draw_depth_ticks(ticks, L, out);
  }
}

}  // namespace gp::render::detail
