#include "figures/plot.hpp"

#include <algorithm>
#include <mutex>
#include <cstdio>
#include <stdexcept>

#include <plplot/plplot.h>

#include "sinks/atomic_file.hpp"

namespace gp::plot {

namespace {

struct Rgb {
  int r, g, b;
};
// Index 0 is the background; 1 black; then Okabe–Ito.
const Rgb kPalette[] = {{255, 255, 255}, {0, 0, 0},      {230, 159, 0}, {86, 180, 233}, {0, 158, 115},
                        {240, 228, 66},  {0, 114, 178}, {213, 94, 0},  {204, 121, 167}, {140, 140, 140}};

std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

double tx(double v, bool log) { return log ? std::log10(v) : v; }
bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// Data range of a panel (in axis units, log10 for log axes), with a margin.
void panel_window(const Panel& p, double& x0, double& x1, double& y0, double& y1) {
  double xl = INFINITY, xh = -INFINITY, yl = INFINITY, yh = -INFINITY;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!usable(s.x[i], p.logx) || !usable(s.y[i], p.logy)) continue;
      xl = std::min(xl, tx(s.x[i], p.logx)), xh = std::max(xh, tx(s.x[i], p.logx));
      yl = std::min(yl, tx(s.y[i], p.logy)), yh = std::max(yh, tx(s.y[i], p.logy));
    }
  for (const auto& d : p.discs)
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      xl = std::min(xl, d.x[i] - d.r[i]), xh = std::max(xh, d.x[i] + d.r[i]);
      yl = std::min(yl, d.y[i] - d.r[i]), yh = std::max(yh, d.y[i] + d.r[i]);
    }
  if (!std::isfinite(xl)) xl = 0, xh = 1;
  if (!std::isfinite(yl)) yl = 0, yh = 1;
  if (xh - xl <= 0) xl -= 0.5, xh += 0.5;
  if (yh - yl <= 0) yl -= 0.5, yh += 0.5;
  const double mx = p.discs.empty() ? 0.04 * (xh - xl) : 0.0, my = p.discs.empty() ? 0.06 * (yh - yl) : 0.0;
  x0 = std::isfinite(p.xmin) ? tx(p.xmin, p.logx) : xl - mx;
  x1 = std::isfinite(p.xmax) ? tx(p.xmax, p.logx) : xh + mx;
  y0 = std::isfinite(p.ymin) ? tx(p.ymin, p.logy) : yl - my - p.room_bottom * (yh - yl);
  y1 = std::isfinite(p.ymax) ? tx(p.ymax, p.logy) : yh + my + p.room_top * (yh - yl);
}

void draw_series(const Panel& p, const Series& s) {
  std::vector<PLFLT> x, y;
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
    if (usable(s.x[i], p.logx) && usable(s.y[i], p.logy)) x.push_back(tx(s.x[i], p.logx)), y.push_back(tx(s.y[i], p.logy));
  if (x.empty()) return;
  plcol0(s.colour);
  if (s.style != Style::Markers && x.size() > 1) {
    pllsty(s.line_style);
    plwidth(s.line_width);
    plline(PLINT(x.size()), x.data(), y.data());
    pllsty(1);
    plwidth(1.0);
  }
  if (s.y_err.size() == s.y.size()) {
    std::vector<PLFLT> ex, lo, hi;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double a = s.y[i] - s.y_err[i], b = s.y[i] + s.y_err[i];
      if (usable(s.x[i], p.logx) && usable(a, p.logy) && usable(b, p.logy))
        ex.push_back(tx(s.x[i], p.logx)), lo.push_back(tx(a, p.logy)), hi.push_back(tx(b, p.logy));
    }
    if (!ex.empty()) {
      plwidth(s.line_width);
      plerry(PLINT(ex.size()), ex.data(), lo.data(), hi.data());
      plwidth(1.0);
    }
  }
  if (s.style != Style::Line) {
    plschr(0.0, s.marker_scale * p.text_scale);
    plstring(PLINT(x.size()), x.data(), y.data(), s.marker.c_str());
    plschr(0.0, p.text_scale);
  }
}

void draw_legend(const Panel& p) {
  std::vector<const Series*> entries;
  for (const auto& s : p.series)
    if (!s.label.empty()) entries.push_back(&s);
  if (entries.empty()) return;
  const int n = int(entries.size());
  std::vector<PLINT> opt(n), text_col(n), line_col(n), line_sty(n), sym_col(n), sym_num(n), box_col(n, 0), box_pat(n, 0);
  std::vector<PLFLT> line_w(n), sym_scale(n), box_scale(n, 0), box_lw(n, 0);
  std::vector<const char*> text(n), sym(n);
  for (int i = 0; i < n; ++i) {
    const Series& s = *entries[i];
    opt[i] = (s.style != Style::Markers ? PL_LEGEND_LINE : 0) | (s.style != Style::Line ? PL_LEGEND_SYMBOL : 0);
    text_col[i] = Black;
    line_col[i] = sym_col[i] = s.colour;
    line_sty[i] = s.line_style;
    line_w[i] = s.line_width;
    sym_scale[i] = s.marker_scale;
    sym_num[i] = 1;
    text[i] = s.label.c_str();
    sym[i] = s.marker.c_str();
  }
  PLINT pos = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT;
  switch (p.legend_at) {
    case Panel::Corner::TopLeft: pos |= PL_POSITION_TOP | PL_POSITION_LEFT; break;
    case Panel::Corner::TopRight: pos |= PL_POSITION_TOP | PL_POSITION_RIGHT; break;
    case Panel::Corner::BottomLeft: pos |= PL_POSITION_BOTTOM | PL_POSITION_LEFT; break;
    case Panel::Corner::BottomRight: pos |= PL_POSITION_BOTTOM | PL_POSITION_RIGHT; break;
  }
  PLFLT w = 0, h = 0;
  pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, pos, 0.02, 0.02, 0.07, 0, Black, 1, 0, 0, n, opt.data(),
           0.8, 0.75 * p.text_scale, 1.8, 0.0, text_col.data(), text.data(), box_col.data(), box_pat.data(),
           box_scale.data(), box_lw.data(), line_col.data(), line_sty.data(), line_w.data(), sym_col.data(),
           sym_scale.data(), sym_num.data(), sym.data());
}

void draw_notes(const Panel& p, double x0, double x1, double y0, double y1) {
  if (p.notes.empty()) return;
  plcol0(Black);
  plschr(0.0, 0.7 * p.text_scale);
  const bool right = p.notes_at == Panel::Corner::TopRight || p.notes_at == Panel::Corner::BottomRight;
  const bool top = p.notes_at == Panel::Corner::TopLeft || p.notes_at == Panel::Corner::TopRight;
  const double fx = right ? 0.98 : 0.02, just = right ? 1.0 : 0.0;
  const double line = 0.055 * (y1 - y0) / std::max(0.3, (p.vy1 - p.vy0) / 0.78);
  const int n = int(p.notes.size());
  for (int i = 0; i < n; ++i) {
    const double y = top ? y1 - 0.06 * (y1 - y0) - i * line : y0 + 0.04 * (y1 - y0) + (n - 1 - i) * line;
    plptex(x0 + fx * (x1 - x0), y, 1.0, 0.0, just, p.notes[i].c_str());
  }
  plschr(0.0, p.text_scale);
}

// Decades k with 10^k inside [a0, a1] (log10 units).
int decades_inside(double a0, double a1) { return int(std::floor(a1 + 1e-9) - std::ceil(a0 - 1e-9)) + 1; }

// PLplot labels log axes only at decades; an axis spanning less than about
// two decades would carry no numbers, so label the "nice" minor ticks
// (1, 2, 3, 5 × 10^k, or every integer multiple when narrower) ourselves.
void label_short_log_axis(const char* side, double a0, double a1) {
  const double span = a1 - a0;
  const std::vector<int> mult = span > 0.6 ? std::vector<int>{1, 2, 3, 5} : std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9};
  for (int k = int(std::floor(a0)) - 1; k <= int(std::ceil(a1)); ++k)
    for (int m : mult) {
      const double v = m * std::pow(10.0, k), lv = std::log10(v);
      if (lv < a0 - 1e-9 || lv > a1 + 1e-9) continue;
      char buf[32];
      if (k >= 0 && k < 5) std::snprintf(buf, sizeof buf, "%d", int(std::lround(v)));
      else std::snprintf(buf, sizeof buf, "%g", v);
      const double pos = (lv - a0) / span;
      if (side[0] == 'b') plmtex("b", 1.6, pos, 0.5, buf);
      else plmtex("lv", 0.6, pos, 1.0, buf);
    }
}

void draw_panel(const Panel& p) {
  double x0, x1, y0, y1;
  panel_window(p, x0, x1, y0, y1);
  plschr(0.0, p.text_scale);
  if (p.equal_aspect)
    plvpas(p.vx0, p.vx1, p.vy0, p.vy1, (y1 - y0) / (x1 - x0));
  else
    plvpor(p.vx0, p.vx1, p.vy0, p.vy1);
  plwind(x0, x1, y0, y1);
  for (const auto& d : p.discs)
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      const bool outline = i < d.outline_only.size() && d.outline_only[i];
      plcol0(d.fill[i]);
      plarc(d.x[i], d.y[i], d.r[i], d.r[i], 0.0, 360.0, 0.0, outline ? 0 : 1);
      if (!outline) {  // thin dark rim so touching grains stay distinguishable
        plcol0(Black);
        plarc(d.x[i], d.y[i], d.r[i], d.r[i], 0.0, 360.0, 0.0, 0);
      }
    }
  for (const auto& s : p.series) draw_series(p, s);
  plcol0(Black);
  plwidth(1.0);
  if (p.axes) {
    const bool short_x = p.logx && decades_inside(x0, x1) < 2, short_y = p.logy && decades_inside(y0, y1) < 2;
    std::string xo = std::string(short_x ? "bcst" : "bcnst") + (p.logx ? "l" : "");
    std::string yo = std::string(short_y ? "bcstv" : "bcnstv") + (p.logy ? "l" : "");
    plbox(xo.c_str(), 0.0, 0, yo.c_str(), 0.0, 0);
    if (short_x) label_short_log_axis("b", x0, x1);
    if (short_y) label_short_log_axis("l", y0, y1);
    pllab(p.xlabel.c_str(), p.ylabel.c_str(), p.title.c_str());
  } else if (!p.title.empty()) {
    plmtex("t", 1.0, 0.5, 0.5, p.title.c_str());
  }
  draw_notes(p, x0, x1, y0, y1);
  draw_legend(p);
}

}  // namespace

Colour nth_colour(int i) {
  static const Colour cycle[] = {Blue, Vermilion, Green, Orange, Purple, SkyBlue, Grey, Yellow};
  return cycle[((i % 8) + 8) % 8];
}

void save_png(const Figure& f, const std::filesystem::path& path) {
  std::lock_guard<std::mutex> lock(plplot_mutex());
  const auto tmp = temp_path_for(path);
  plsdev("pngcairo");
  plsfnam(tmp.c_str());
  plspage(90.0, 90.0, f.width, f.height, 0, 0);
  plscmap0n(16);
  for (int i = 0; i < int(std::size(kPalette)); ++i) plscol0(i, kPalette[i].r, kPalette[i].g, kPalette[i].b);
  plinit();
  pladv(0);
  for (const auto& p : f.panels) draw_panel(p);
  if (!f.caption.empty()) {
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    plcol0(Black);
    plschr(0.0, 0.62);
    // Line pitch from the character height PLplot will use (mm) over the page height (mm).
    PLFLT def_ht = 0, ht = 0, px0 = 0, px1 = 0, py0 = 0, py1 = 0;
    plgchr(&def_ht, &ht);
    plgspa(&px0, &px1, &py0, &py1);
    const double step = py1 > py0 ? 1.6 * ht / (py1 - py0) : 16.0 / f.height;
    std::vector<std::string> lines;
    for (std::size_t a = 0, b; a <= f.caption.size(); a = b + 1) {
      b = f.caption.find('\n', a);
      if (b == std::string::npos) b = f.caption.size();
      lines.push_back(f.caption.substr(a, b - a));
    }
    for (std::size_t i = 0; i < lines.size(); ++i)
      plptex(0.5, 0.6 * step + step * double(lines.size() - 1 - i), 1.0, 0.0, 0.5, lines[i].c_str());
  }
  plend1();
  std::error_code ec;
  if (!std::filesystem::exists(tmp, ec) || std::filesystem::file_size(tmp, ec) == 0)
    throw std::runtime_error("PLplot (pngcairo) wrote nothing for " + path.string() +
                             " (is the plplot-driver-cairo package installed?)");
  commit_temp(tmp, path);
}

}  // namespace gp::plot
