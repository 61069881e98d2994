// Colour bar (gradient, ticks, labels, title) and the header text.
#include <cmath>
#include <cstdio>

#include "colour_map.hpp"
#include "frame_geometry.hpp"
#include "text.hpp"

namespace gp::render::detail {
namespace {

struct ActiveMap {
  ColourMapId map;
  double floor;  // the part of the map below this is not used
  const ColourScale* scale;
  const char* title;
  const char* brief;  // for short bars
};

ActiveMap active_map(const ViewOptions& opt, const FrameScales& sc) {
  const ColouringInfo& c = colouring_info(opt.colouring);
  const ColourMapId map = frame_colour_map(opt);
  const double floor = frame_map_floor(opt);
  switch (opt.colouring) {
    case Colouring::ForceTotal: return {map, floor, &sc.force, c.bar_title, c.bar_brief};
    case Colouring::ForceDynamic: return {map, floor, &sc.dynamic, c.bar_title, c.bar_brief};
    case Colouring::Kinetic: break;
  }
  return {map, floor, &sc.ke, c.bar_title, c.bar_brief};
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

void draw_colour_bar(const ViewOptions& opt, const FrameScales& sc, const Layout& L, DrawList& out) {
  const Rect R = L.colour_bar;
  if (R.empty()) return;
  const ActiveMap m = active_map(opt, sc);
  ColourBar& bar = out.colour_bar;
  out.has_colour_bar = true;
  bar.rect = R;
  bar.title = m.title;
  constexpr int kStops = 64;
  for (int k = 0; k < kStops; ++k) {
    const double t = k / double(kStops - 1);
    bar.stops.push_back(sample(m.map, m.floor + (1 - m.floor) * t));
  }
  const int max_ticks = std::max(2, static_cast<int>(R.height() / (3 * line_height(L.unit))));
  bar.ticks = m.scale->ticks(max_ticks);

  const float u = L.unit;
  out.overlay.rects.push_back({R, {0, 0, 0, 0}, {70, 76, 92, 255}, std::max(1.0f, 0.5f * u)});
  if (!opt.show_text) return;
  float label_right = R.x1;
  for (const auto& t : bar.ticks) {
    const float y = R.y1 - t.t * R.height();
    out.overlay.segments.push_back({{R.x1, y}, {R.x1 + 2 * u, y}, u, kText});
    out.overlay.texts.push_back({{R.x1 + 6 * u, y - 0.5f * text_height(u)}, t.label, kText, u, Align::Left});
    label_right = std::max(label_right, R.x1 + 6 * u + text_width(t.label, u));
  }
  // Title rotated along the bar, right of the labels (matplotlib's colorbar look). The range's
  // name outlasts the title when the bar is short: without it, colours can't be compared.
  const std::string range = opt.colour_range.empty() ? "" : "range: " + opt.colour_range;
  auto with_range = [&](const char* t) { return range.empty() ? std::string(t) : std::string(t) + "; " + range; };
  std::string title = fit_text({with_range(m.title), with_range(m.brief), range.empty() ? m.brief : range}, R.height(), u);
  if (!title.empty())
    out.overlay.texts.push_back({{label_right + 2 * u, 0.5f * (R.y0 + R.y1)}, std::move(title), kTextDim, u,
                                 Align::Centre, true});
}

void draw_header(const ColumnSnapshot& s, const ViewOptions& opt, const Layout& L, DrawList& out) {
  const float u = L.unit;
  const Rect H = L.header;
  std::string title = opt.title;
  if (title.empty()) {
    title = "grainpulse  " + std::to_string(s.dimension) + "D column";
    if (cut_open(s))
      title += "  " + std::to_string(s.width) + " x " + std::to_string(s.breadth) + " x " + std::to_string(s.rows) +
               " grains, cut open at y = B/2";
    else
      title += s.width > 1 ? "  " + std::to_string(s.width) + " x " + std::to_string(s.rows) + " grains"
                           : "  " + std::to_string(s.rows) + " grains";
  }
  out.overlay.texts.push_back({{H.x0, H.y0}, title, kText, u, Align::Left});
  const char* mode = colouring_info(opt.colouring).legend;
  if (text_width(title, u) + text_width(mode, u) + 8 * u <= H.width())
    out.overlay.texts.push_back({{H.x1, H.y0}, mode, kTextDim, u, Align::Right});

  // Time, front depth, c, c/c0: spelled out when there is room, compact when not.
  const double ratio = (std::isfinite(s.c) && std::isfinite(s.c0) && s.c0 != 0) ? s.c / s.c0 : NAN;
  const std::string t = fixed(s.time, 2), z = fixed(s.front_depth, 1);
  const std::string c = std::isfinite(s.c) ? format_number(s.c, 4) : std::string("n/a");
  const std::string r = std::isfinite(ratio) ? fixed(ratio, 3) : std::string("n/a");
  const std::string row = cut_open(s) ? "layer" : "row";
  const std::string line = fit_text({"t = " + t + "     front depth = " + z + " " + row + "s     c = " + c + " " + row +
                                         "s/t     c/c0 = " + r,
                                     "t = " + t + "   front depth = " + z + "   c = " + c + "   c/c0 = " + r,
                                     "t=" + t + " front=" + z + " c=" + c + " c/c0=" + r},
                                    H.width(), u);
  out.overlay.texts.push_back({{H.x0, H.y0 + line_height(u)}, line.empty() ? "t=" + t : line, kText, u,
                               Align::Left});
}

}  // namespace gp::render::detail
