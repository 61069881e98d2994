#include "layout.hpp"

#include <algorithm>
#include <cmath>

#include "text.hpp"

namespace gp::render {

Layout compute_layout(const ViewOptions& opt, double main_aspect, double detail_aspect) {
  Layout L;
  const float W = static_cast<float>(opt.width), H = static_cast<float>(opt.height);
  // 1 font unit per 360 px of height (2 at 720p, 3 at 1080p), unless the width is small.
  L.unit = std::max(1.0f, std::round(std::min(H / 360.0f, W / 560.0f)));
  const float u = L.unit;
  L.pad = std::round(5 * u);
  const float lh = line_height(u);
  const bool text = opt.show_text;

  float top = L.pad, bottom = H - L.pad;
  if (text) {
    L.header = {L.pad, L.pad, W - L.pad, L.pad + 2 * lh};
    L.caption_y = L.header.y1 + 0.5f * L.pad;
    top = L.caption_y + lh;
  }
  if (opt.show_overview && text) bottom -= lh + 2 * u;  // decade labels under the overview
  const float body_h = bottom - top;

  float left = L.pad, right = W - L.pad;
  if (opt.show_colour_bar) {
    const float title_w = text ? lh : 0;
    const float label_w = text ? text_width("+0.000", u) + 7 * u : 0;
    const float bar_w = std::max(6.0f, 7 * u);
    const float x1 = right - title_w - label_w;
    L.colour_bar = {x1 - bar_w, top, x1, bottom};
    right = L.colour_bar.x0 - 8 * u;
  }

  L.tick_label_width = text ? text_width("00000", u) + 5 * u : 2 * u;
  const float gap = L.gap = 12 * u;  // between panels, where the zoom connectors run
  const bool detail = detail_aspect > 0;
  const int panels = 1 + (detail ? 1 : 0) + (opt.show_overview ? 1 : 0) + (opt.show_profiles ? 1 : 0);
  const float avail = std::max(8.0f, right - left - panels * L.tick_label_width - (panels - 1) * gap);
  // Three plots that need room for a curve each; the rest as before.
  const float pw = opt.show_profiles ? std::floor(avail * (opt.show_overview ? 0.45f : 0.6f)) : 0.0f;

  // Column views as tall as the body unless that makes them too wide.
  auto fit = [&](double aspect, float max_w, float& w, float& h) {
    w = static_cast<float>(aspect) * body_h;
    h = body_h;
    if (w > max_w) {
      w = max_w;
      h = static_cast<float>(max_w / aspect);
    }
    w = std::max(w, 1.0f);
  };
  float mw, mh, dw = 0, dh = 0;
  const float views = avail - pw;  // for the overview and the column views
  fit(main_aspect, views * (opt.show_overview ? 0.25f : detail ? 0.4f : 1.0f), mw, mh);
  if (detail) fit(detail_aspect, views * (opt.show_overview ? 0.35f : 0.6f), dw, dh);

  float x = left;
  if (opt.show_overview) {
    const float ow = avail - mw - dw - pw;
    L.overview = {x + L.tick_label_width, top, x + L.tick_label_width + ow, bottom};
    x = L.overview.x1 + gap;
  } else {
    x += std::floor(0.5f * (avail - mw - dw - pw));  // centre the column views
  }
  x += L.tick_label_width;
  L.column = {x, top + 0.5f * (body_h - mh), x + mw, top + 0.5f * (body_h + mh)};
  if (detail) {
    x = L.column.x1 + gap + L.tick_label_width;
    L.detail = {x, top + 0.5f * (body_h - dh), x + dw, top + 0.5f * (body_h + dh)};
  }
  if (opt.show_profiles) {  // the main view's rows, so its depths line up with the grains
    x = (detail ? L.detail.x1 : L.column.x1) + gap + L.tick_label_width;
    L.profiles = {x, L.column.y0, x + std::max(pw, 3.0f), L.column.y1};
  }
  return L;
}

}  // namespace gp::render
