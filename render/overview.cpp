// The overview: the whole column as kinetic energy per row against depth
// (surface at the top), binned to pixel rows so 10 000 rows cost one rect per
// pixel, with the main view's window and the front marked.
#include <algorithm>
#include <cmath>
#include <vector>

#include "colour_map.hpp"
#include "frame_geometry.hpp"
#include "text.hpp"

namespace gp::render::detail {

void draw_overview(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& f,
                   const FrameScales& sc, const Layout& L, DrawList& out) {
  const Rect P = L.overview;
  if (P.empty() || s.rows <= 0) return;
  const float u = L.unit;
  DrawLayer& layer = out.overview;
  layer.clip = P;
  layer.rects.push_back({P, kPanel, {}, 0});

  // Decade grid lines first, so the bars cover them.
  // As many decade labels as fit side by side ("1e-10" plus a gap each).
  const int fit = static_cast<int>(P.width() / (text_width("1e-10", u) + 8 * u));
  const std::vector<ColourBarTick> decades = sc.profile.ticks(std::max(2, fit));
  for (const auto& t : decades) {
    const float x = P.x0 + t.t * P.width();
    layer.rects.push_back({{x, P.y0, x + std::max(1.0f, 0.5f * u), P.y1}, {44, 48, 60, 255}, {}, 0});
  }

  // Max row KE per slot: one slot per pixel row, or per grain row when the
  // column has fewer rows than pixels. Max, not mean, so a one-row-thin front
  // survives binning.
  const int slots = std::max(1, std::min(s.rows, static_cast<int>(P.height())));
  thread_local std::vector<double> slot_max;
  slot_max.assign(slots, 0.0);
  const int per = layer_size(s);  // a 3D layer (W·B grains) is one row here
  const std::size_t n = static_cast<std::size_t>(s.rows) * per;
  if (s.vz.size() >= n) {
    for (int r = 0; r < s.rows; ++r) {
      double row = 0;
      for (int c = 0; c < per; ++c) {
        const int i = r * per + c;
        if (s.present.empty() || s.present[i]) row += kinetic_energy(s, i);
      }
      const long long depth = s.rows - 1 - r;
      const int b = static_cast<int>(depth * slots / s.rows);
      slot_max[b] = std::max(slot_max[b], row);
    }
  }
  // Kinetic energy as the grains show it when they show it (render.colour_map), else viridis.
  const ColourMapId overview_map = opt.colouring == Colouring::Kinetic ? frame_colour_map(opt) : ColourMapId::Viridis;
  const float slot_h = P.height() / slots;
  for (int b = 0; b < slots; ++b) {
    const double t = sc.profile.to_t(slot_max[b]);
    if (t <= 0) continue;
    const float y0 = P.y0 + b * slot_h;
    layer.rects.push_back({{P.x0, y0, P.x0 + static_cast<float>(t) * P.width(), y0 + slot_h},
                           sample(overview_map, t), {}, 0});
  }

  // The main view's window, joined to the main view's corners.
  auto depth_y = [&](double d) { return P.y0 + static_cast<float>((d + 0.5) / s.rows) * P.height(); };
  const double half = 0.5 * f.rows.shown;
  draw_zoom_band({P.x0, depth_y(f.rows.centre_depth - half), P.x1, depth_y(f.rows.centre_depth + half)}, f.panel, L,
                 out);

  if (std::isfinite(s.front_depth)) {
    const float y = depth_y(s.front_depth);
    layer.segments.push_back({{P.x0, y}, {P.x1, y}, std::max(1.0f, 0.5f * u), kFront});
    if (opt.show_text)
      layer.texts.push_back({{P.x1 - 2 * u, y - line_height(u)}, "front", kFront, u, Align::Right});
  }
  out.overlay.rects.push_back({P, {0, 0, 0, 0}, {70, 76, 92, 255}, std::max(1.0f, 0.5f * u)});

  if (!opt.show_text) return;
  // Axis labels: decades below, depth on the right, caption above.
  for (const auto& t : decades)
    out.overlay.texts.push_back({{P.x0 + t.t * P.width(), P.y1 + 2 * u}, t.label, kTextDim, u, Align::Centre});
  const double step = nice_step(s.rows, 8);
  for (double d = 0; d < s.rows; d += step) {
    const float y = depth_y(d);
    out.overlay.segments.push_back({{P.x0 - 3 * u, y}, {P.x0 - u, y}, u, kTextDim});
    out.overlay.texts.push_back({{P.x0 - 5 * u, y - 0.5f * text_height(u)}, format_number(d, 6), kTextDim, u,
                                 Align::Right});
  }
  const bool layers = cut_open(s);
  std::string caption = fit_text({layers ? "kinetic energy per layer, whole column" : "kinetic energy per row, whole column",
                                  layers ? "KE per layer" : "KE per row", "KE"},
                                 P.width() + L.gap - 2 * u, u);
  if (!caption.empty()) out.overlay.texts.push_back({{P.x0, L.caption_y}, std::move(caption), kTextDim, u, Align::Left});
}

}  // namespace gp::render::detail
