#include "study/loglog_plot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <plplot/plplot.h>

#include "sinks/atomic_file.hpp"

namespace gp {

namespace {

struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

bool usable(double v) { return std::isfinite(v) && v > 0; }

void draw_panel(const PlotPanel& p) {
  Range rx, ry;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (usable(s.x[i]) && usable(s.y[i])) rx.add(std::log10(s.x[i])), ry.add(std::log10(s.y[i]));
  if (rx.empty()) rx = {0, 1};
  if (ry.empty()) ry = {0, 1};
  // Whole decades, with a little air.
  const double x0 = std::floor(rx.lo - 0.05), x1 = std::ceil(rx.hi + 0.05);
  const double y0 = std::floor(ry.lo - 0.05), y1 = std::ceil(ry.hi + 0.05);
  pladv(0);
  plvpor(0.19, 0.94, 0.14, 0.9);
  plwind(x0, x1, y0, y1);
  plcol0(1);
  plwidth(1.0);
  plbox("bcglnst", 0.0, 0, "bcglnstv", 0.0, 0);
  plmtex("b", 3.0, 0.5, 0.5, p.xlabel.c_str());
  plmtex("l", 4.4, 0.5, 0.5, p.ylabel.c_str());
  plmtex("t", 1.5, 0.5, 0.5, p.title.c_str());

  std::vector<PLINT> opt, text_col, line_col, line_sty, sym_col, sym_num;
  std::vector<PLFLT> line_w, sym_scale;
  std::vector<const char*> text, syms;
  int colour = 2;
  for (const auto& s : p.series) {
    std::vector<PLFLT> lx, ly;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (usable(s.x[i]) && usable(s.y[i])) lx.push_back(std::log10(s.x[i])), ly.push_back(std::log10(s.y[i]));
    plscol0(colour, s.rgb[0], s.rgb[1], s.rgb[2]);
    plcol0(colour);
    plwidth(2.0);
    if (lx.size() > 1) plline(PLINT(lx.size()), lx.data(), ly.data());
    if (!lx.empty()) plstring(PLINT(lx.size()), lx.data(), ly.data(), "#(728)");
    if (!lx.empty() && !s.end_label.empty()) plptex(lx.front(), ly.front(), 1.0, 0.0, 1.1, (s.end_label + " ").c_str());
    opt.push_back(PL_LEGEND_LINE | PL_LEGEND_SYMBOL);
    text_col.push_back(1);
    line_col.push_back(colour);
    line_sty.push_back(1);
    line_w.push_back(2.0);
    sym_col.push_back(colour);
    sym_scale.push_back(1.0);
    sym_num.push_back(1);
    text.push_back(s.label.c_str());
    syms.push_back("#(728)");
    ++colour;
  }
  plwidth(1.0);
  if (!opt.empty() && p.legend != LegendCorner::None) {
    PLFLT lw, lh;
    PLINT corner = PL_POSITION_INSIDE;
    switch (p.legend) {
      case LegendCorner::LowerLeft: corner |= PL_POSITION_LEFT | PL_POSITION_BOTTOM; break;
      case LegendCorner::UpperLeft: corner |= PL_POSITION_LEFT | PL_POSITION_TOP; break;
      case LegendCorner::LowerRight: corner |= PL_POSITION_RIGHT | PL_POSITION_BOTTOM; break;
      case LegendCorner::UpperRight:
      case LegendCorner::None: corner |= PL_POSITION_RIGHT | PL_POSITION_TOP; break;
    }
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, corner,
             0.02, 0.02, 0.08, 0, 1, 1, 0, 0, PLINT(opt.size()), opt.data(), 1.0, 0.9, 2.0, 1.0, text_col.data(),
             text.data(), nullptr, nullptr, nullptr, nullptr, line_col.data(), line_sty.data(), line_w.data(),
             sym_col.data(), sym_scale.data(), sym_num.data(), syms.data());
  }
}

}  // namespace

void write_loglog_png(const std::filesystem::path& path, const std::vector<PlotPanel>& panels, int width, int height) {
  if (panels.empty()) throw std::runtime_error("write_loglog_png: nothing to plot");
  const std::filesystem::path tmp = temp_path_for(path);
  plsdev("pngcairo");
  plsfnam(tmp.c_str());
  plspage(0, 0, width, height, 0, 0);
  plscol0(0, 255, 255, 255);  // background
  plscol0(1, 0, 0, 0);        // axes and text
  plssub(PLINT(panels.size()), 1);
  plinit();
  plschr(0, 0.9);
  for (const auto& p : panels) draw_panel(p);
  plend();
  if (!std::filesystem::exists(tmp))
    throw std::runtime_error("PLplot wrote no " + tmp.string() + " (is the pngcairo driver, plplot-driver-cairo, installed?)");
  commit_temp(tmp, path);
}

}  // namespace gp
