// `grainpulse figures --quick`: the headline numbers of figures.json against the paper's and
// physics.md's predictions, each within a band that follows from what the quick set can measure
// (measured values and the reason for each width beside every band), and the figure PNGs
// checked for content: data colours inside the plot boxes, grains and force chains in the
// column pictures. The last test case feeds blank and emptied images to the same checkers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "png_content.hpp"
#include "quick_figures.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
namespace P = gp::test::png;

namespace {

// One `grainpulse figures --quick` per build, shared by every figure-level test case
// (tests/impure/quick_figures.hpp: stamped with the binary, serialised by a lock file).
const gp::test::QuickFigures& quick() { return gp::test::quick_figures(); }

const json& figures_json() {
  const auto& q = quick();
  REQUIRE(q.rc == 0);
  REQUIRE(q.j.is_object());
  return q.j;
}

double get(const json& j, const char* key) {
  INFO("figures.json key " << key);
  REQUIRE(j.contains(key));
  REQUIRE(j[key].is_number());
  return j[key].get<double>();
}

// physics.md, written out here rather than taken from the program: 1D chain, m = r_c = 1, g = 0.01,
// the contact below depth z carries the weight of z grains: a n δ^(n−1) = g z, k = a n (n−1) δ^(n−2),
// c0 = sqrt(k) grains per unit time, and ω0 = sqrt(k/m) the same number.
double c0_1d(double n, double a, double z) {
  const double g = 0.01;
  const double delta = std::pow(g * z / (a * n), 1.0 / (n - 1.0));
  return std::sqrt(a * n * (n - 1.0) * std::pow(delta, n - 2.0));
}

// ---------------------------------------------------------------------------------------------
// Picture checkers: each returns what is missing (empty = the picture shows its content).

struct CurveExpect {
  const char* name;
  P::Rgb colour;
  long min_pixels;     // pixels of the colour inside the plot box, outside legends
  double min_span;     // fraction of the box's columns they occupy
  int trend = 0;       // +1: rises from left to right (c(z)), −1: falls (ξ(z)), 0: not checked
};
using PanelExpect = std::vector<CurveExpect>;

bool frame_pixel(P::Rgb p) {  // PLplot's antialiased black frame: grey, ~120–140 on a white page
  const int hi = std::max({p.r, p.g, p.b}), lo = std::min({p.r, p.g, p.b});
  return hi < 180 && hi - lo < 16;
}

struct Boxes {
  std::vector<P::Box> panels, inner;
};
Boxes plot_boxes(const P::Image& im) {
  Boxes b;
  const auto all = P::rectangles(im, frame_pixel, 100);
  b.panels = P::outer(all);
  for (const auto& r : all)
    if (std::none_of(b.panels.begin(), b.panels.end(), [&](const P::Box& o) { return o.x0 == r.x0 && o.y0 == r.y0 && o.x1 == r.x1 && o.y1 == r.y1; }))
      b.inner.push_back(r);
  return b;
}

std::vector<std::string> check_plot(const P::Image& im, const std::vector<PanelExpect>& panels) {
  std::vector<std::string> missing;
  if (im.empty()) return {"image does not decode"};
  const Boxes b = plot_boxes(im);
  if (b.panels.size() != panels.size()) {
    missing.push_back("found " + std::to_string(b.panels.size()) + " plot boxes, expected " + std::to_string(panels.size()));
    return missing;
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const P::Box& box = b.panels[i];
    if (box.width() < 200 || box.height() < 200) missing.push_back("plot box " + std::to_string(i) + " smaller than 200 px");
    for (const auto& e : panels[i]) {
      const auto c = P::census(im, box, P::near(e.colour), b.inner);
      const std::string where = "panel " + std::to_string(i) + ", " + e.name + ": ";
      if (c.count < e.min_pixels)
        missing.push_back(where + std::to_string(c.count) + " pixels, expected ≥ " + std::to_string(e.min_pixels));
      if (c.span < e.min_span) missing.push_back(where + "spans " + std::to_string(c.span) + " of the box, expected ≥ " + std::to_string(e.min_span));
      const double dy = c.mean_y_left - c.mean_y_right;  // image rows grow downwards: a rising curve has dy > 0
      if (e.trend != 0 && (c.count_left == 0 || c.count_right == 0 || e.trend * dy < 0.1 * box.height()))
        missing.push_back(where + (e.trend > 0 ? "does not rise" : "does not fall") + " by 10 % of the box height from the left third to the right third");
    }
  }
  return missing;
}

// The project's renderer (Figs. 1, 10 when built with render/): dark page, each column inside a
// 1 px light-blue frame (120, 200, 255), grains filled (62, 66, 80), static force chains in the
// inferno map, voids as rings (150, 152, 168), heavy grains filled pale sand (214, 204, 170) with the
// same thin rim and outer radius as the others (src/cli/figure_pictures.cpp: the renderer's thick
// dark ring made them look smaller), and an inferno colour bar right of each column.
struct ColumnExpect {
  bool voids = false, heavy = false;
};

bool saturated(P::Rgb p) { return std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}) >= 60; }
bool frame_blue(P::Rgb p) { return std::abs(p.r - 120) <= 40 && std::abs(p.g - 200) <= 40 && p.b >= 215; }

std::vector<P::Box> column_frames(const P::Image& im) { return P::outer(P::rectangles(im, P::near({120, 200, 255}, 12), 150)); }

std::vector<std::string> check_columns(const P::Image& im, const std::vector<ColumnExpect>& expect) {
  std::vector<std::string> missing;
  if (im.empty()) return {"image does not decode"};
  const auto frames = column_frames(im);
  if (frames.size() != expect.size()) {
    missing.push_back("found " + std::to_string(frames.size()) + " column frames, expected " + std::to_string(expect.size()));
    return missing;
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const P::Box& f = frames[i];
    const std::string where = "column " + std::to_string(i) + ": ";
    const double area = double(f.width() - 4) * (f.height() - 4);
    if (f.height() < f.width()) missing.push_back(where + "frame wider than tall");
    const long heavy = P::census(im, f, P::near({214, 204, 170}, 6)).count;
    const long grains = P::census(im, f, P::near({62, 66, 80}, 6)).count + heavy;
    const long chains = P::census(im, f, [](P::Rgb p) { return saturated(p) && !frame_blue(p); }).count;
    const long rings = P::census(im, f, P::near({150, 152, 168}, 6)).count;
    const long dark_rings = P::census(im, f, P::near({6, 6, 10}, 6)).count;  // the renderer's heavy-grain ring
    // Measured (quick set): grain fill 25–51 % of the frame, force chains 12–31 %, void rings
    // 1837 / 4550 px at ε = 5 / 12.5 % and none in the pristine column; pale heavy-grain fill
    // 117 000 px (of 297 000 grain-fill px) at mass fraction 0.5, none without defects, and no
    // thick dark ring left anywhere (0 px).
    if (grains < 0.15 * area) missing.push_back(where + "grain fill covers " + std::to_string(grains / area) + " of the frame, expected ≥ 0.15");
    if (dark_rings > 100) missing.push_back(where + std::to_string(dark_rings) + " thick dark ring pixels: heavy grains drawn smaller than the others");
    if (chains < 0.05 * area) missing.push_back(where + "force chains cover " + std::to_string(chains / area) + " of the frame, expected ≥ 0.05");
    if (expect[i].voids && rings < 400) missing.push_back(where + std::to_string(rings) + " void-ring pixels, expected ≥ 400");
    if (!expect[i].voids && rings > 50) missing.push_back(where + std::to_string(rings) + " void-ring pixels in a column without voids");
    if (expect[i].heavy && heavy < 30000) missing.push_back(where + std::to_string(heavy) + " pale heavy-grain pixels, expected ≥ 30000");
    if (!expect[i].heavy && heavy > 100) missing.push_back(where + std::to_string(heavy) + " pale heavy-grain pixels in a column without mass defects");
    // The colour bar: within 120 px right of the frame, bright yellow at the top, purple further down.
    long top_yellow = 0, low_purple = 0;
    for (int y = f.y0; y <= f.y1; ++y)
      for (int x = f.x1 + 3; x < std::min(im.width, f.x1 + 120); ++x) {
        const P::Rgb p = im.at(x, y);
        if (y < f.y0 + f.height() / 4 && p.r > 200 && p.g > 200 && p.b < 200) ++top_yellow;
        if (y > f.y0 + f.height() / 2 && p.r > 60 && p.g < 60 && p.b > 60) ++low_purple;
      }
    if (top_yellow < 50 || low_purple < 50)
      missing.push_back(where + "no inferno colour bar right of the column (" + std::to_string(top_yellow) + " yellow, " +
                        std::to_string(low_purple) + " purple pixels)");
  }
  return missing;
}

// PLplot disc pictures (the static-load map beside Fig. 1, and Figs. 1, 10 without render/): the
// panels side by side in equal thirds (halves), discs filled SkyBlue (load 0.7–1.3 of the row mean,
// or pristine mass), Blue / Vermilion (under- / over-loaded, or defect mass). (Voids are 1 px Grey
// outlines, not told apart from the discs' antialiased black rims by colour: not counted.)
struct DiscExpect {
  double min_marked = 0, max_marked = 1;  // (Blue + Vermilion) / all disc pixels
};
std::vector<std::string> check_discs(const P::Image& im, const std::vector<DiscExpect>& expect) {
  std::vector<std::string> missing;
  if (im.empty()) return {"image does not decode"};
  const int n = int(expect.size());
  for (int i = 0; i < n; ++i) {
    const P::Box part{i * im.width / n, 0, (i + 1) * im.width / n - 1, im.height - 1};
    const long light = P::census(im, part, P::near(P::colours::SkyBlue), {}, 0).count;
    const long marked = P::census(im, part, P::near(P::colours::Blue), {}, 0).count + P::census(im, part, P::near(P::colours::Vermilion), {}, 0).count;
    const std::string where = "panel " + std::to_string(i) + ": ";
    const double all = double(light + marked);
    // 28 rows × 8 grains of ~30 px diameter: ~1.5e5 disc pixels per panel.
    if (all < 20000) missing.push_back(where + std::to_string(long(all)) + " disc pixels, expected ≥ 20000");
    const double f = all > 0 ? marked / all : 0;
    if (f < expect[i].min_marked || f > expect[i].max_marked)
      missing.push_back(where + "marked fraction " + std::to_string(f) + " outside [" + std::to_string(expect[i].min_marked) + ", " +
                        std::to_string(expect[i].max_marked) + "]");
  }
  return missing;
}

// ---------------------------------------------------------------------------------------------
// What each plot must show (colours: src/figures/plot.cpp's Okabe–Ito palette, in the order the
// figures assign them). Minimum pixel counts are about a third of the quick set's measured ones,
// spans about two thirds (measured in the comments), so a font or antialiasing change passes
// while an empty plot (0 pixels) cannot.
namespace C = P::colours;

const PanelExpect kSpeed1d = {  // fig3 / fig4: measured Blue 2955 / 2524 px, span 0.49; Vermilion 5800; Green 2900
    {"weak c(z) (Blue)", C::Blue, 800, 0.3, +1},
    {"v = 0.1 (Vermilion)", C::Vermilion, 1500, 0.3, 0},
    {"v = 0.5 (Green)", C::Green, 800, 0.3, 0}};
const PanelExpect kSpeed2d = {  // fig5 / fig6: measured Blue 2951 / 2671 px, span 0.41; Vermilion 4901
    {"weak c(z) (Blue)", C::Blue, 800, 0.25, +1},
    {"v = 0.5 (Vermilion)", C::Vermilion, 1500, 0.25, 0}};
// Figs. 3–6, lower panel: the weak pulse relative to c0 (Blue), the fit line and c0 itself (Black,
// Grey); measured Blue 2105–3135 px, spans 0.24–0.36 (the points start at half the fit's start); Grey 1051–2041.
const PanelExpect kSpeedRel = {{"weak c/c0 (Blue)", C::Blue, 700, 0.16, 0}, {"c0 line (Grey)", C::Grey, 350, 0.5, 0}};

std::vector<PanelExpect> expected_plot(int fig) {
  switch (fig) {
    case 2:  // measured: t = 4 Green 1639 px span 0.54, t = 2 Vermilion 948, t = 1 Blue 586
      return {{{"t = 4 (Green)", C::Green, 500, 0.35, 0}, {"t = 2 (Vermilion)", C::Vermilion, 300, 0.15, 0}, {"t = 1 (Blue)", C::Blue, 200, 0.07, 0}}};
    case 3:
    case 4:
      return {kSpeed1d, kSpeedRel};
    case 5:
    case 6:
      return {kSpeed2d, kSpeedRel};
    case 7:  // panels: ξ(z), residuals against the fit, ξ(a = 1e4)/ξ(a = 3.6e5). Measured (ξ falls in the first):
             // v = 1 Blue 3838 px span 0.67, v = 0.3 Orange 8344 / 0.70, v = 0.1 Green 6723 / 0.71, LM fit Vermilion
             // 1184 / 0.61, a = 1e4 Grey 1648 / 0.65; residuals Blue 2232 / 0.66, Eq. (14) Black 525 / 0.56;
             // the ratio Grey 1410 / 0.82, falling
      return {{{"v = 1 (Blue)", C::Blue, 1200, 0.45, -1},
               {"v = 0.3 (Orange)", C::Orange, 2500, 0.45, -1},
               {"v = 0.1 (Green)", C::Green, 2000, 0.45, -1},
               {"LM fit (Vermilion)", C::Vermilion, 400, 0.4, 0},
               {"a = 1e4 (Grey)", C::Grey, 500, 0.4, -1}},
              {{"measured − fit (Blue)", C::Blue, 700, 0.4, 0}, {"Eq. (14) − fit (Black)", C::Black, 150, 0.35, 0}},
              {{"a-sensitivity ratio (Grey)", C::Grey, 450, 0.5, -1}}};
    case 8: {  // panels in checker order (a) traces, (c) pulse vs Eq. (16), (b) spectra, (d) ω99 vs depth. Measured:
               // (a) z = 1600 Purple 566 px span 0.38 (drawn last, over the others), window Grey 763; (c) 479–621 px
               // per depth, spans 0.36–0.89, Eq. (16) Black 903 / 0.60, thermal chain Grey 1661 / 0.75; (b) 563–814
               // px, spans 0.40–0.65; (d) pulse Blue 549, wake Vermilion 676 (markers), 2ω0(z) Black 801 / 0.99
      PanelExpect spectra;
      for (auto [n, c] : {std::pair{"z = 100 (Blue)", C::Blue}, {"z = 200 (Vermilion)", C::Vermilion}, {"z = 400 (Green)", C::Green},
                          {"z = 800 (Orange)", C::Orange}, {"z = 1600 (Purple)", C::Purple}})
        spectra.push_back({n, c, 150, 0.2, 0});
      PanelExpect relative = spectra;
      relative.push_back({"Eq. (16) (Black)", C::Black, 300, 0.4, 0});
      relative.push_back({"thermal chain (Grey)", C::Grey, 500, 0.5, 0});
      return {{{"z = 1600 trace (Purple)", C::Purple, 180, 0.25, 0}, {"window edges (Grey)", C::Grey, 250, 0.0, 0}},
              relative,
              spectra,
              {{"pulse ω99 (Blue)", C::Blue, 180, 0.05, 0}, {"wake ω99 (Vermilion)", C::Vermilion, 220, 0.05, 0},
               {"2ω0(z) (Black)", C::Black, 250, 0.65, 0}}};
    }
    case 9: {  // panels in the checker's order, left column first: (a), (c), (b), (d)
      // measured (a): 880–2648 px per ε (fit lines, markers, error bars), spans 0.76–0.81, rising;
      // (c): 934–2031 px, spans 0.44–0.48 (the legend's box is left out); (b): Blue 1375 (rising),
      // Vermilion 1766, spans ≥ 0.9; (d): Blue 574, Vermilion 798, spans 0.51.
      PanelExpect a;
      for (auto [n, c, px] : {std::tuple{"ε = 0 (Blue)", C::Blue, 450}, {"ε = 2.5 % (Vermilion)", C::Vermilion, 800},
                              {"ε = 5 % (Green)", C::Green, 500}, {"ε = 7.5 % (Orange)", C::Orange, 450},
                              {"ε = 10 % (Purple)", C::Purple, 500}, {"ε = 12.5 % (SkyBlue)", C::SkyBlue, 280}})
        a.push_back({n, c, px, 0.5, +1});
      const PanelExpect c = {{"voids 2.5 % (Blue)", C::Blue, 500, 0.3, 0}, {"voids 12.5 % (Vermilion)", C::Vermilion, 600, 0.3, 0},
                             {"voids W = 16 (Green)", C::Green, 300, 0.3, 0}};
      const PanelExpect b = {{"held (Blue)", C::Blue, 450, 0.6, +1}, {"free (Vermilion)", C::Vermilion, 550, 0.6, 0}};
      const PanelExpect d = {{"held (Blue)", C::Blue, 180, 0.33, 0}, {"free (Vermilion)", C::Vermilion, 250, 0.33, 0}};
      return {a, c, b, d};
    }
    case 11: {  // 2D (left) and 1D (right), c above and m̄^(1/3) c below; measured 955–6634 px per fraction
      PanelExpect p = {{"f = 0 (Blue)", C::Blue, 350, 0.25, +1}, {"f = 0.25 (Vermilion)", C::Vermilion, 350, 0.25, +1},
                       {"f = 0.5 (Green)", C::Green, 350, 0.25, +1}};
      return {p, p, p, p};
    }
    default:
      return {};
  }
}

fs::path figure_file(const fs::path& dir, int fig) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".png" && name.rfind("fig" + std::to_string(fig) + "_", 0) == 0 && name.find("load_map") == std::string::npos)
      return e.path();
  }
  return {};
}

P::Image load_figure(int fig) {
  const fs::path p = figure_file(quick().dir, fig);
  INFO("Fig. " << fig << ": " << p);
  REQUIRE(!p.empty());
  std::string err;
  P::Image im = P::load(p, &err);
  INFO(err);
  REQUIRE(!im.empty());
  return im;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("figures --quick exits 0 with no figure errors and writes Figs. 1–11 as decodable PNGs, figures.json with every headline key, no temporary files") {
  const auto& q = quick();
  REQUIRE(q.rc == 0);
  REQUIRE(q.j.is_object());
  const json& j = q.j;
  CHECK_FALSE(j.contains("errors"));
  for (const char* k : {"slope_1d_n2.5", "slope_1d_n6", "slope_2d_n2.5", "slope_2d_n6"}) {
    INFO(k);
    REQUIRE(j[k].is_object());
    for (const char* f : {"measured", "err", "predicted"}) CHECK(j[k][f].is_number());
  }
  for (const char* k : {"void_prefactor", "mass_collapse", "xi_fit"}) CHECK(j[k].is_object());
  CHECK(j["spectra"].is_array());
  std::set<int> figures_drawn;
  for (const auto& e : fs::directory_iterator(q.dir)) {
    const std::string name = e.path().filename().string();
    CHECK(e.path().extension() != ".tmp");
    if (e.path().extension() != ".png") continue;
    if (name.rfind("fig", 0) == 0) figures_drawn.insert(std::atoi(name.c_str() + 3));
    std::string err;
    const P::Image im = P::load(e.path(), &err);
    INFO(name << " " << err);
    CHECK(im.width >= 600);
    CHECK(im.height >= 600);
  }
  CHECK(figures_drawn == std::set<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});
}

// Fits of log c against log z from z = 100 (quick columns: 1D 2000 grains, z = 100–1500; 2D W = 8,
// 600 rows, z = 100–440), v = 0.01. The prediction is computed here, (n − 2)/(2(n − 1)).
// Measured (quick): 1D n = 5/2: 0.16658 (−0.0001); 2D n = 5/2: 0.16516 (−0.0015); 1D n = 6: 0.39770
// (−0.0023); 2D n = 6: 0.39558 (−0.0044); 1D n = 3: 0.24973 (−0.0003); 2D n = 3: 0.24805 (−0.0019);
// 1D n = 10 (a = 1e13): 0.44120 (−0.0032); 2D n = 10: 0.43889 (−0.0056). The nominal fit errors
// (1e-4–3e-4) are not the precision: the slope moves with the fit start (z = 80 / 130: ±0.0003 in 1D,
// ±0.0005 in 2D; n = 10: 2D 0.4386 / 0.4396, 1D 0.4410 / 0.4416; n = 3: ±0.0001) and with the kick
// (v = 0.005 / 0.02 give +0.0007 / −0.0024 from the prediction for 1D n = 5/2, −0.0010 / −0.0051 for
// 1D n = 6, +0.0004 / −0.0058 for 2D n = 5/2, −0.0026 / −0.0084 for 2D n = 6), because a v = 0.01
// kick is not yet weak near z = 100 (c/c0 − 1 = +0.07 % (n = 5/2) … +0.7 % (n = 6) … +1.1 % (n = 10)
// at z = 100, falling with depth) — a one-sided bias, below the prediction; the 2D lattice adds its
// own: the long-wave c0(z) of physics.md fitted over z = 100–440 has slope −0.0004 (n = 5/2), −0.001
// (n = 3, 6), −0.0007 (n = 10) from the prediction (compaction tilts the bonds). The full set (z =
// 100–8000 / 100–6000) measures −0.0014 (1D n = 6), −0.0020 (1D n = 10), −0.0027 (2D n = 6), −0.0029
// (2D n = 10). Bands: symmetric where the bias is small against them, one-sided room for the known
// low bias; every band is narrower than 0.01, so a prediction 0.01 off in either direction fails.
TEST_CASE("figures --quick: weak-pulse slope of c(z) is (n−2)/(2(n−1)) within ±0.0015 (1D, n = 5/2 and 3), ±0.003 (2D, n = 5/2), ±0.005 (1D, n = 6), −0.007/+0.003 (2D, n = 6), −0.004/+0.003 (2D, n = 3), −0.006/+0.003 (1D, n = 10), −0.009/+0.003 (2D, n = 10)") {
  const json& j = figures_json();
  struct Band {
    const char* key;
    double n, below, above;
  };
  for (const Band& b : {Band{"slope_1d_n2.5", 2.5, 0.0015, 0.0015}, Band{"slope_2d_n2.5", 2.5, 0.003, 0.003},
                        Band{"slope_1d_n6", 6.0, 0.005, 0.005}, Band{"slope_2d_n6", 6.0, 0.007, 0.003},
                        Band{"slope_1d_n3", 3.0, 0.0015, 0.0015}, Band{"slope_2d_n3", 3.0, 0.004, 0.003},
                        Band{"slope_1d_n10", 10.0, 0.006, 0.003}, Band{"slope_2d_n10", 10.0, 0.009, 0.003}}) {
    INFO(b.key);
    REQUIRE(j.contains(b.key));
    const double predicted = (b.n - 2.0) / (2.0 * (b.n - 1.0));
    const double measured = get(j[b.key], "measured");
    INFO(b.key << ": measured " << measured << " ± " << j[b.key]["err"] << " (nominal), predicted " << predicted);
    CHECK(get(j[b.key], "predicted") == Approx(predicted).epsilon(1e-12));
    CHECK(measured > predicted - b.below);
    CHECK(measured < predicted + b.above);
    for (double wrong : {predicted - 0.01, predicted + 0.01}) {  // the band decides: 0.01 off would fail
      INFO("a prediction of " << wrong << " would pass");
      CHECK_FALSE((measured > wrong - b.below && measured < wrong + b.above));
    }
  }
}

// c0(z) written out from the sum rule (physics.md), not the program's function. Measured c/c0
// (quick, v = 0.01): n = 5/2 0.99991 / 0.99891 / 0.99929 at z = 100 / 300 / 1000; n = 6 1.0075 /
// 1.0030 / 1.0009 — the finite-amplitude excess of a v = 0.01 kick, falling with depth. Bands: 0.3 %
// for n = 5/2 (3× the largest deviation; the z vs z + 1 load convention alone is 0.17 % at z = 100),
// 1 % for n = 6 (above the +0.75 % excess at z = 100). The program's c0 must equal the formula.
// n = 3 (a = 1e4) and n = 10 (a = 1e13), from figures.slopes at z = 100 and 1000: measured c/c0 =
// 1.0005 / 0.9995 (n = 3) and 1.0108 / 1.0015 (n = 10, the kick's excess again); bands 0.3 % and 1.5 %.
TEST_CASE("figures --quick: 1D weak-pulse c(z) at z = 100, 300, 1000 is the long-wave c0 = sqrt(a n (n−1) δ^(n−2)) from the sum rule, to 0.3 % (n = 5/2, 3), 1 % (n = 6) and 1.5 % (n = 10)") {
  const json& j = figures_json();
  for (auto [fig, n, a, band] : {std::tuple{"fig3", 2.5, 1e4, 0.003}, std::tuple{"fig4", 6.0, 1e8, 0.01}}) {
    const auto& rows = j["figures"][fig]["c_over_c0"];
    REQUIRE(rows.size() >= 3);
    for (const auto& r : rows) {
      const double z = r["z"].get<double>(), c0 = c0_1d(n, a, z);
      INFO(fig << " z = " << z << ": c = " << r["c"] << ", c0 (formula) = " << c0 << ", program's c0 = " << r["c0"]);
      CHECK(r["c0"].get<double>() == Approx(c0).epsilon(1e-9));
      CHECK(std::fabs(r["c"].get<double>() / c0 - 1.0) < band);
    }
  }
  int checked = 0;
  for (const auto& run : j["figures"]["slopes"]["runs"]) {
    if (run["dim"].get<int>() != 1) continue;
    const double n = run["n"].get<double>(), a = run["a"].get<double>();
    if (n != 3.0 && n != 10.0) continue;
    const double band = n == 3.0 ? 0.003 : 0.015;
    REQUIRE(run["c_over_c0"].size() == 2);
    for (const auto& r : run["c_over_c0"]) {
      const double z = r["z"].get<double>(), c0 = c0_1d(n, a, z);
      INFO("n = " << n << ", a = " << a << ", z = " << z << ": c = " << r["c"] << ", c0 (formula) = " << c0);
      CHECK(r["c0"].get<double>() == Approx(c0).epsilon(1e-9));
      CHECK(std::fabs(r["c"].get<double>() / c0 - 1.0) < band);
      ++checked;
    }
  }
  CHECK(checked == 4);
}

// Figs. 3 and 5 (6 and 4) in one unit of distance. Long-wave theory with the uncompacted lattice
// (θ = 30°, row spacing h = (√3/2) r_c), written out here: at a distance D below the surface the
// chain's contact carries f1 = m g D, the 2D column has z2 = D/h rows above and each of a grain's two
// bonds carries f2 = m g z2 / (2 cos θ) = (2/3) f1; the plane-wave stiffness is 2 k cos²θ = (3/2) k
// and k ∝ f^(2p), p = (n − 2)/(2(n − 1)); in distance per time c_2D/c_1D = h sqrt(3/2) (2/3)^p =
// (3/(2√2)) (2/3)^p: 0.9914 for n = 5/2, 0.9019 for n = 6. In the figures' own units (rows/τ over
// grains/τ at the same z) f2/f1 = 1/√3: sqrt(3/2) 3^(−p/2) = 1.1176 and 0.9832. Measured (quick, D =
// 100–443): 0.9908–0.9915 and 0.8935–0.8954 (−0.7 … −0.9 %: the compaction, δ ≈ 0.03 at n = 6,
// tilts the bonds and shortens the rows); rows over grains 1.1169–1.1181 and 0.9782–0.9789. The full
// set (D to ~6000) measures down to 0.9856 and 0.8875. Band 1.5 % (1.6× the largest departure). So
// the paper's "2D ≈ 1D" holds in the same units for n = 5/2 (within 1.5 % of 1, while rows/τ and
// grains/τ differ by > 10 %) and in rows against grains for n = 6 (within 3 %, while in the same
// units 2D is > 8 % slower).
TEST_CASE("figures --quick: at the same distance below the surface the 2D weak pulse runs at (3/(2√2))(2/3)^p of the 1D one to 1.5 % (2D ≈ 1D for n = 5/2, 10 % slower for n = 6), and at the same z at sqrt(3/2) 3^(−p/2)") {
  const json& j = figures_json();
  const auto& by_n = j["figures"]["speed_1d_vs_2d"]["by_n"];
  REQUIRE(by_n.size() == 2);
  for (const auto& e : by_n) {
    const double n = e["n"].get<double>(), p = (n - 2.0) / (2.0 * (n - 1.0));
    const double same_D = 3.0 / (2.0 * std::sqrt(2.0)) * std::pow(2.0 / 3.0, p), same_z = std::sqrt(1.5) * std::pow(3.0, -p / 2.0);
    REQUIRE(e["table"].size() >= 5);
    for (const auto& r : e["table"]) {
      const double ratio = r["ratio"].get<double>(), native = r["ratio_native_units_same_z"].get<double>();
      INFO("n = " << n << ", D = " << r["D"] << ": c2D/c1D = " << ratio << " (theory " << same_D << "), same z " << native
                  << " (theory " << same_z << "), row spacing " << r["row_spacing_2d"]);
      CHECK(std::fabs(ratio / same_D - 1.0) < 0.015);
      CHECK(std::fabs(native / same_z - 1.0) < 0.015);
      CHECK(r["row_spacing_2d"].get<double>() == Approx(std::sqrt(3.0) / 2.0).epsilon(0.03));  // compacted below (√3/2) r_c
      CHECK(r["row_spacing_2d"].get<double>() < std::sqrt(3.0) / 2.0);
      if (n == 2.5) {
        CHECK(std::fabs(ratio - 1.0) < 0.015);
        CHECK(native > 1.10);
      } else {
        CHECK(ratio < 0.92);
        CHECK(std::fabs(native - 1.0) < 0.03);
      }
    }
  }
}

// Figs. 5, 6 with sideways noise (quick: W = 8, 600 rows to z = 400, and 300 rows; x = 1e-12, 1e-6).
// The symmetric runs have no sideways motion at all (exactly 0). The noise itself holds at most
// ½ k x² per bond, k < 2400 at the bottom of a 600-row column (n = 5/2), 4 bonds per grain: below
// 1e-20 of energy for x = 1e-12, ~2e-14 of the pulse's 4e-4 — measured, the sideways kinetic
// energy reaches 3.5e-6 of the pulse's (600 rows; the lattice amplifies it by > 1e8: the deepest rows
// buckle first), 8e-11 in 300 rows. Yet the pulse does not notice: c(z) changes by 1e-14 / 3e-11 at
// z = 100 / 300 and the amplitude by 3e-10 (x = 1e-12); by ≤ 2e-5 and ≤ 3e-5 (x = 1e-6). Bands 1e-8
// and 2e-4 (≥ 6× the measured); slope change (same depths): measured ≤ 5e-5 — band 5e-4. With n = 6
// (a = 1e8) the noisy columns buckle within t ≈ 11 (600 rows) and every noisy run ends in a named
// stop (the energy guard, or the front's stall), not a hang or NaN.
TEST_CASE("figures --quick, Figs. 5 and 6 with sideways noise: the symmetric runs have exactly zero sideways kinetic energy, 1e-12 noise grows to > 1e-8 of the pulse energy yet moves c(z) by < 1e-8, 1e-6 noise by < 2e-4, and n = 6 noisy columns end in named stops") {
  const json& j = figures_json();
  for (const char* fig : {"fig5", "fig6"}) {
    INFO(fig);
    CHECK(get(j["figures"][fig]["symmetry"], "sideways_ke_max") == 0.0);
    CHECK(get(j["figures"][fig]["symmetry"], "symmetry_broken_time") < 0);
  }
  const auto& runs = j["figures"]["noise_2d"]["runs"];
  int completed = 0, stopped = 0;
  for (const auto& r : runs) {
    INFO(r["run"]);
    const double n = r["n"].get<double>(), x = r["amplitude"].get<double>();
    if (n == 6.0) {
      CHECK(r["status"] == "stopped");
      const std::string e = r["error"].get<std::string>();
      CHECK((e.find("energy error") != std::string::npos || e.find("stalled") != std::string::npos));
      ++stopped;
      continue;
    }
    REQUIRE(r["status"] == "completed");
    ++completed;
    const double side = get(r, "sideways_ke_max_over_pulse_energy");
    if (x == 1e-12 && r["rows"].get<int>() == 600) CHECK(side > 1e-8);
    CHECK(side > 0);
    const double band = x == 1e-12 ? 1e-8 : 2e-4;
    REQUIRE(r["at_depths"].size() >= 1);
    for (const auto& a : r["at_depths"]) {
      INFO("z = " << a["z"] << ": c change " << a["c_rel_change"] << ", amplitude change " << a["amplitude_rel_change"]);
      CHECK(std::fabs(a["c_rel_change"].get<double>()) < band);
      CHECK(std::fabs(a["amplitude_rel_change"].get<double>()) < band);
    }
    INFO("slope change " << r["slope"]["change"]);
    CHECK(std::fabs(r["slope"]["change"].get<double>()) < 5e-4);
  }
  CHECK(completed == 4);
  CHECK(stopped == 4);
}

// Fig. 9's columns with sideways noise (quick: 300 rows, ε = 0 and 12.5 %). The voids already break
// the symmetry (sideways motion 0.26 of the pulse energy without noise). Measured: x = 1e-12 moves
// c(z) by ≤ 6e-8 and k (A/A0 = 1 − kε) by 1e-7; x = 1e-6 moves c(z) by ≤ 1.7 % (ε = 12.5 %) and
// k by −0.004 (1.245 → 1.242). Bands: 1e-6 for c and k at x = 1e-12; for x = 1e-6, c within 5 % and k
// within 0.03 of the noise-free k — the scatter of k between void placements (σ_seed = 0.030, see
// the Fig. 9 test): the noise moves k by less than one placement does.
TEST_CASE("figures --quick, Fig. 9 with sideways noise: 1e-12 noise changes c(z) and the void prefactor slope k by < 1e-6, 1e-6 noise changes c(z) by < 5 % and k by less than one void placement's scatter (0.03)") {
  const json& j = figures_json();
  const auto& f = j["figures"]["fig9_noise"];
  const double k0 = get(f["prefactor_fits"]["no_noise"], "k");
  const double k12 = get(f["prefactor_fits"]["noise_1e-12"], "k"), k6 = get(f["prefactor_fits"]["noise_1e-06"], "k");
  INFO("k: no noise " << k0 << ", x = 1e-12 " << k12 << ", x = 1e-6 " << k6);
  CHECK(std::fabs(k12 - k0) < 1e-6);
  CHECK(std::fabs(k6 - k0) < 0.03);
  REQUIRE(f["runs"].size() == 4);
  for (const auto& r : f["runs"]) {
    INFO(r["run"] << ": c change max " << r["c_rel_change_max"]);
    REQUIRE(r.contains("c_rel_change_max"));
    CHECK(r["depths"].get<int>() >= 10);
    CHECK(get(r, "c_rel_change_max") < (r["amplitude"].get<double>() == 1e-12 ? 1e-6 : 0.05));
  }
}

// Light and heavy defects (quick: fractions 0.25, 0.5 and the pristine column; 1D 2000 grains, 2D
// 300 rows). Over six (four) placements, measured with these columns: q = 0.321 ± 0.010 per placement
// (1D, μ = 0.1; two of six placements stop: light grains at the surface outrun the pulse), 0.332 ±
// 0.010 (1D, μ = 0.5), 0.318 ± 0.014 (2D, μ = 0.5); the quick set's own placement: 0.322, 0.326,
// 0.318, and 0.332 / 0.334 for μ = 2. Band ±0.035 in 1D and ±0.05 in 2D (3.5 σ_seed); q = 1/2 (mass
// without the load) and 1/6 lie more than 0.1 away. Where the paper's front cannot be followed —
// heavy grains of 5 m near the surface (1D and 2D), light ones of 0.1 m in 2D — the run must end in a
// stop that names it (the fastest row left behind the leading edge), never a NaN or a hang.
TEST_CASE("figures --quick, light and heavy mass defects: m̄^q c collapses at q = 1/3 ± 0.035 (1D) and ± 0.05 (2D) for every ratio whose pulse can be followed, and every other run ends in a named stop") {
  const json& j = figures_json();
  const auto& mr = j["figures"]["mass_ratios"];
  int collapses = 0, stops = 0;
  for (const char* dim : {"1d", "2d"})
    for (const auto& r : mr[dim]["by_ratio"]) {
      const double mu = r["mass_ratio"].get<double>();
      INFO(dim << " μ = " << mu << ": fractions " << r["fractions"] << ", q = " << r["collapse_exponent"]["q"]);
      for (const auto& st : r["stopped"]) {
        const std::string e = st["error"].get<std::string>();
        INFO(st["run"] << ": " << e);
        CHECK(e.find("fastest row") != std::string::npos);
        CHECK(e.find("nan") == std::string::npos);
        ++stops;
      }
      if (r["fractions"].size() < 3) continue;
      const double q = r["collapse_exponent"]["q"].get<double>();
      CHECK(std::fabs(q - 1.0 / 3.0) < (std::string(dim) == "1d" ? 0.035 : 0.05));
      CHECK(std::fabs(q - 0.5) > 0.1);
      CHECK(std::fabs(q - 1.0 / 6.0) > 0.1);
      CHECK(r["spread_rel"].get<double>() < 0.5 * r["spread_rel_unscaled"].get<double>());
      ++collapses;
    }
  CHECK(collapses == 5);  // 1D μ = 0.1, 0.5, 2; 2D μ = 0.5, 2
  CHECK(stops == 6);      // 1D μ = 5 (2), 2D μ = 0.1 (2), 2D μ = 5 (2)
}

// Fig. 9 on the quick set: W = 8, 300 rows, ε = 2.5 … 12.5 %, two placements (seeds 1, 2), fits over
// z = 30–220 and 60–220; one 16-wide placement at 10 %; the zero-mass-defect model (12.5 % of the
// grains at mass 0.01). Bands from test_void_prefactor's eight placements of the same column
// (σ_seed of the held k 0.032 at z = 30–220, mean 1.225): two placements give 1.225 ± 3·0.032/√2
// = ±0.068 (measured 1.254), and the paper's k = 1 lies below that by more than 3·0.032/√2. The
// free k scatters by σ_seed 0.19–0.36 per placement: two cannot place it, only its range-dependence
// is asserted (over 8 placements, in test_void_prefactor). The zero-mass model: Eq. (18) gives
// c/c_pristine = m̄^(−1/3) = 1.045 (m̄ = 0.87625, computed here); measured A/A0 1.037 (z = 30–220),
// 1.042 (60–220), full set 1.043: band 2 %, and above 1 by more than 3 % — voids at the same ε give
// 0.85. Sideways kinetic energy behind the pulse at the end: 21–25 % of the kick with voids (every ε,
// quick and full), exactly 0 in the pristine column (its rows move as a whole): band > 10 %, == 0.
// Relaxation: residual kinetic energy ≤ 2e-17 over the quick set's void columns against a pulse
// energy of 4e-4: band 1e-15.
TEST_CASE("figures --quick, Fig. 9: with the exponent held k = 1.225 ± 0.068 over two placements and above the paper's 1, zero-mass defects speed the pulse up by m̄^(−1/3) ± 2 % where voids slow it, voids send more than 10 % of the kick sideways, and figures.json names the supported protocol") {
  const json& j = figures_json();
  const auto& vp = j["void_prefactor"];
  REQUIRE(vp["columns"].size() == 2);
  const auto& col = vp["columns"][0];
  CHECK(col["width"] == 8);
  REQUIRE(col["ranges"].size() == 2);
  const auto& r = col["ranges"][0];
  CHECK(r["fit_range"][0] == 30.0);
  REQUIRE(r["by_eps"].size() == 5);
  const double k = get(r["k_fixed"], "mean");
  const double sigma_seed = 0.032, band = 3 * sigma_seed / std::sqrt(2.0);
  INFO("held k = " << k << " ± " << r["k_fixed"]["se"] << ", free k = " << r["k_free"]["mean"] << " ± " << r["k_free"]["se"]);
  CHECK(r["k_fixed"]["n"] == 2);
  CHECK(std::fabs(k - 1.225) < band);
  CHECK(k - 1.0 > band);
  // Every ε's prefactor below the pristine one, falling with ε, in both protocols' tables.
  double last = 1.0;
  for (const auto& b : r["by_eps"]) {
    const double rel = get(b["A_rel_fixed"], "mean");
    CHECK(rel < last);
    last = rel;
    CHECK(std::isfinite(get(b["A_rel_free"], "mean")));
    CHECK(std::fabs(get(b, "eps") - b["eps_nominal"].get<double>()) < 0.002);  // whole voids per block of rows
  }
  // The verdict is computed and says which protocol and why.
  const auto& v = vp["verdict"];
  CHECK(v["supported_protocol"].is_string());
  CHECK(v["why_the_protocols_differ"].get<std::string>().find("L") != std::string::npos);
  CHECK(get(v, "range_scan_spread_free") > get(v, "range_scan_spread_fixed"));
  // Zero-mass defects: faster than the pristine column, as Eq. (18) says.
  REQUIRE(vp["zero_mass_defect"].size() == 1);
  const auto& zm = vp["zero_mass_defect"][0];
  REQUIRE(zm.contains("fits"));
  CHECK(zm["status"] == "completed");
  const double mbar = 1.0 - 0.125 * (1.0 - 0.01);
  CHECK(get(zm, "mean_mass") == Approx(mbar).epsilon(1e-6));
  for (const auto& f : zm["fits"]) {
    const double rel = get(f, "A_rel_fixed");
    INFO("zero-mass A/A0 over z = " << f["fit_range"] << ": " << rel << ", Eq. (18): " << std::pow(mbar, -1.0 / 3.0));
    CHECK(std::fabs(rel / std::pow(mbar, -1.0 / 3.0) - 1) < 0.02);
    CHECK(rel > 1.03);
  }
  // Sideways kinetic energy: none in the pristine column, a fifth of the kick with voids.
  for (const auto& c : vp["columns"])
    for (const auto& e : c["sideways_kinetic_energy"]) {
      INFO("W = " << c["width"] << ", ε = " << e["eps_nominal"] << ": sideways KE behind the pulse " << e["behind_sideways_rel"]["mean"]);
      if (e["eps_nominal"].get<double>() == 0) CHECK(get(e["max_rel"], "mean") == 0.0);
      else CHECK(get(e["behind_sideways_rel"], "mean") > 0.10);
    }
  CHECK(vp["refused"].empty());
  CHECK(get(vp["relaxation"], "worst_residual_ke_watch") < 1e-15);
  for (const auto& rx : vp["relaxation"]["paper_column_seed1"]) {
    CHECK_FALSE(rx["void_closed"].get<bool>());
    CHECK_FALSE(rx["reorganised"].get<bool>());
  }
}

// Eq. (18): c ∼ (m̄ z)^(1/6)/sqrt(m̄), so m̄^q c collapses for q = 1/3 (n = 5/2). Measured (quick, mass
// ratio 2, fractions 0 / 0.25 / 0.5): best q = 0.3335 (2D), 0.3325 (1D); over placements (seeds 1–6
// 1D, 1–4 2D) q = 0.333 ± 0.008 (1D) and 0.339 ± 0.010 (2D) per placement. Band ±0.035: 3.5 σ_seed;
// q = 1/2 (mass without the load), 1/6 or 0 (no scaling) lie ≥ 0.17 away. Spreads (max over depths
// of (max − min)/mean): scaled 2D 0.040 (placements 0.035–0.082), 1D 0.048 (0.047–0.055), rms 2D
// 0.025 (0.020–0.031); unscaled 0.168 (0.15–0.20). Bands: 0.10 / 0.08 / 0.04, and the scaled spread
// below half the unscaled one (measured ratio 0.24).
TEST_CASE("figures --quick, Fig. 11: m̄^q c collapses best at q = 1/3 ± 0.035 (Eq. 18) in 2D and 1D, the m̄^(1/3) c spread is below half the unscaled one, < 10 % (2D) and < 8 % (1D)") {
  const json& j = figures_json();
  const auto& m = j["mass_collapse"];
  const double q2 = get(m, "exponent"), q1 = get(m, "exponent_1d");
  INFO("best collapse exponent: 2D " << q2 << ", 1D " << q1 << "; spread " << m["spread_rel"] << " (rms " << m["spread_rel_rms"]
                                     << "), 1D " << m["spread_rel_1d"] << ", unscaled " << m["spread_rel_unscaled"]);
  CHECK(std::fabs(q2 - 1.0 / 3.0) < 0.035);
  CHECK(std::fabs(q1 - 1.0 / 3.0) < 0.035);
  CHECK(get(m, "spread_rel") < 0.10);
  CHECK(get(m, "spread_rel_rms") < 0.04);
  CHECK(get(m, "spread_rel_1d") < 0.08);
  CHECK(get(m, "spread_rel") < 0.5 * get(m, "spread_rel_unscaled"));
  REQUIRE(m["mean_mass"].size() == 3);
  for (std::size_t i = 0; i < 3; ++i)  // m̄ = 1 + f (ratio − 1), the fractions met to one grain in 2400
    CHECK(m["mean_mass"][i].get<double>() == Approx(1.0 + m["fractions"][i].get<double>() * (get(m, "mass_ratio") - 1.0)).margin(1e-3));
}

// Eq. (14) (n = 3, v = 1) against ξ(z) of the quick 1D chain (3000 grains) at a = 3.6e5 (Π = 6e5,
// physics.md; a is calibrated to Eq. 14, so this checks the shape, not a prediction): measured
// −0.9 … −4.1 % at the 23 depths z = 100–2400 (16 per decade from z = 3; the strong pulse's c
// jitters by ~1 % there). Band 5 %. At a = 1e4 (Π = 1e5) ξ is measured 44–62 % below Eq. (14): it
// must stay more than 30 % below, which a Π-independent ξ would fail (the ratio by depth:
// test_fig_pulse_spectra_shocks.cpp). The quick fit's parameters (fit over 30–2400: b0 = 0.133 ±
// 0.013, α = 1.32 ± 0.12, 1.28 ± 0.13, β = 6.3 ± 0.5, 4.8 ± 0.5) are not comparable with Eq. (14)'s
// over 100–10 000 (a three-exponential fit is ill-conditioned and its asymptote b0 lies beyond the
// quick range), so the test compares the fitted curve, not the parameters: within 5 % of Eq. (14)
// over 100–2400, with a residual below 0.015 (measured rms 0.0061) and d1 < d2 < d3.
// Nesterenko's speed ratio from the measured F_m/F0: (1 + ξ_N)/(1 + ξ) − 1 measured within −0.022 …
// −0.005 at z ≥ 100; band 3 %.
TEST_CASE("figures --quick, Fig. 7: ξ(z) for v = 1, a = 3.6e5 and its LM fit are within 5 % of the paper's Eq. (14) over z = 100–2400, at a = 1e4 ξ is more than 30 % smaller, Nesterenko's speed within 3 %") {
  const json& j = figures_json();
  const double B0 = 0.04107, B[3] = {0.2519, 0.4527, 0.8019}, D[3] = {0.0003244, 0.001911, 0.01019};
  auto eq14 = [&](double z) { return B0 + B[0] * std::exp(-D[0] * z) + B[1] * std::exp(-D[1] * z) + B[2] * std::exp(-D[2] * z); };
  const auto& xf = j["xi_fit"];
  REQUIRE(xf["ok"].get<bool>());
  REQUIRE(xf["b"].size() == 3);
  REQUIRE(xf["d"].size() == 3);
  auto fitted = [&](double z) {
    double v = xf["b0"].get<double>();
    for (int i = 0; i < 3; ++i) v += xf["b"][i].get<double>() * std::exp(-xf["d"][i].get<double>() * z);
    return v;
  };
  CHECK(get(xf, "rms_residual") < 0.015);
  std::vector<double> d{xf["d"][0].get<double>(), xf["d"][1].get<double>(), xf["d"][2].get<double>()};
  CHECK(std::is_sorted(d.begin(), d.end()));
  int checked = 0, checked_project = 0;
  for (const auto& run : j["figures"]["fig7"]["runs"]) {
    const double v = run["v_impact"].get<double>(), a = run["a"].get<double>();
    if (v != 1.0) continue;
    for (const auto& p : run["xi"]) {
      const double z = p["z"].get<double>(), xi = p["xi"].get<double>();
      if (z < 100 || z > 2400.5) continue;
      INFO("a = " << a << ", z = " << z << ": ξ = " << xi << ", Eq. (14) " << eq14(z) << ", fit " << fitted(z));
      if (a == 3.6e5) {
        CHECK(std::fabs(xi / eq14(z) - 1.0) < 0.05);
        CHECK(std::fabs(fitted(z) / eq14(z) - 1.0) < 0.05);
        ++checked;
      } else {
        CHECK(xi < 0.7 * eq14(z));
        ++checked_project;
      }
    }
    if (a == 3.6e5)
      for (const auto& nz : run["nesterenko"]) {
        const double z = nz["z"].get<double>();
        if (z < 100) continue;
        for (const auto& p : run["xi"])
          if (std::fabs(p["z"].get<double>() - z) < 1e-9) {
            INFO("Nesterenko at z = " << z << ": ξ_N = " << nz["xi_nesterenko"] << ", ξ = " << p["xi"]);
            CHECK(std::fabs((1 + nz["xi_nesterenko"].get<double>()) / (1 + p["xi"].get<double>()) - 1) < 0.03);
          }
      }
  }
  CHECK(checked >= 20);
  CHECK(checked_project >= 20);
}

// Fig. 8 (1D, n = 5/2, v = 0.05, depths 100–1600), measured on the pulse (passage window) and
// on the wake after it. ω0 is the formula written out (physics.md, load of z grains). Eq. (16)'s
// spectrum 1/sqrt(4ω0² − ω²) holds 99 % of its power below 2ω0 sin(0.99 π/2) = 0.9999 · 2ω0; the
// quick run measures the pulse's ω99/2ω0 = 0.60, 0.45, 0.33, 0.24, 0.17 (full set the same to
// 0.02 %): band < 0.66 at every depth (Eq. 16 puts 54 % of its power above 0.66 · 2ω0), and
// falling with depth. Power of the pulse above 2ω0 (zero for Eq. 16 as for a harmonic chain):
// measured 9.4e-5 at z = 100, falling to 1e-10 at depth; band 1e-3. The wake's ω90 ≤ ω99 and both
// are below 2ω0(z) (its ω99 is the surface's 2ω0(z = 1), 0.46–0.29 of 2ω0(z)). 2D and the wake's
// depth law: test_fig_pulse_spectra_shocks.cpp.
TEST_CASE("figures --quick, Fig. 8: ω0 = sqrt(k(δ(z))/m) from the sum rule, single-grain pulse spectra hold 99 % of their power below 0.66·2ω0(z) at every depth (Eq. 16: 0.9999·2ω0), falling with depth, and < 1e-3 above 2ω0") {
  const json& j = figures_json();
  const auto& sp = j["spectra"];
  REQUIRE(sp.size() == 5);
  double last = 1.0;
  for (const auto& d : sp) {
    const double z = d["z"].get<double>(), w0 = c0_1d(2.5, 1e4, z);
    const json &p = d["pulse"], &w = d["wake"];
    INFO("z = " << z << ": ω0 " << d["omega0"] << " (formula " << w0 << "), pulse " << p.dump() << ", wake " << w.dump());
    CHECK(d["omega0"].get<double>() == Approx(w0).epsilon(1e-9));
    CHECK(d["cutoff_2omega0"].get<double>() == Approx(2 * w0).epsilon(1e-9));
    const double ratio = p["omega_99"].get<double>() / (2 * w0);
    CHECK(ratio < 0.66);
    CHECK(ratio < last);
    last = ratio;
    CHECK(p["omega_90"].get<double>() <= p["omega_99"].get<double>());
    CHECK(p["fraction_above_2omega0"].get<double>() < 1e-3);
    if (!w.is_null()) {
      CHECK(w["omega_90"].get<double>() <= w["omega_99"].get<double>());
      CHECK(w["omega_99"].get<double>() < 2 * w0);
    }
  }
}

// Fig. 2 (2D W = 8, 300 rows, ε = 3.3 %, v = 0.1, quick times 1, 2, 4). The paper: "a large fraction
// of the pulse energy is converted into random motion near the surface". Measured at t = 4: 70.1 %
// of the kinetic energy behind the pulse (seed 1); over placements 1–8: 66.6–70.1 %, mean 68.0 %,
// σ_seed = 1.1 %. Bands: more than half behind (the claim; a pristine-like column has 0.7 %), and
// 0.68 ± 0.05 (≈ 4.5 σ_seed: the quick set reproduces its own placements' mean). The pristine
// column keeps 99.3 % in the pulse (behind 0.66 %: the dispersive tail leaving the 50-row pulse
// window; full set 1 %): band behind < 2 %. At t = 1 no energy is behind either column yet.
TEST_CASE("figures --quick, Fig. 2: with 3.3 % voids more than half the kinetic energy (0.68 ± 0.05) is behind the pulse at t = 4, the pristine column keeps more than 98 % in the pulse") {
  const json& j = figures_json();
  const auto& t = j["figures"]["fig2"]["times"];
  REQUIRE(t.size() == 3);
  const auto& last = t.back();
  INFO("t = " << last["t"] << ": behind " << last["behind_fraction"] << ", pulse " << last["pulse_fraction"] << "; pristine behind "
              << last["pristine"]["behind_fraction"]);
  CHECK(last["behind_fraction"].get<double>() > 0.5);
  CHECK(std::fabs(last["behind_fraction"].get<double>() - 0.68) < 0.05);
  CHECK(last["pristine"]["behind_fraction"].get<double>() < 0.02);
  CHECK(last["pristine"]["pulse_fraction"].get<double>() > 0.98);
  CHECK(t.front()["behind_fraction"].get<double>() < 1e-3);
  CHECK(t.front()["pristine"]["behind_fraction"].get<double>() < 1e-3);
}

TEST_CASE("figures --quick: every plot (Figs. 2–9, 11) has its data colours inside its plot boxes outside the legend, spanning the box, c(z) rises and ξ(z) falls") {
  (void)figures_json();
  for (int fig : {2, 3, 4, 5, 6, 7, 8, 9, 11}) {
    const P::Image im = load_figure(fig);
    const auto missing = check_plot(im, expected_plot(fig));
    INFO("Fig. " << fig << ":" << joined(missing));
    CHECK(missing.empty());
  }
}

// The figures beyond the paper's (issue 19): each panel's data colours inside its box, outside the
// legend (the same checker as Figs. 2–9, 11). Minimum counts about a third of the measured ones,
// spans about two thirds. Measured (quick): same units (a) Blue 1657 px (span 0.41), Vermilion 6106,
// Green 3844, Orange 2960; (b) 2109, 1522. Noise: (a) lines 440 / 400 px; (b) 682 / 582 (spans 0.16 /
// 0.20); (c) 533 / 541 (0.17 / 0.20). Fig. 9 noise: (a) 122 (0.15) / 4427 (0.46); (b) Blue 947
// (0.19), Vermilion 265. Mass ratios: 717, 374; 551, 386 (a few markers each).
TEST_CASE("figures --quick: the figures beyond the paper's (1D and 2D in one unit, slopes against n, sideways noise, mass ratios, 3D columns) have their data colours in every panel") {
  const json& j = figures_json();
  const std::vector<std::pair<const char*, std::vector<PanelExpect>>> figs = {
      {"speed_1d_vs_2d",
       {{{"1D n = 5/2 (Blue)", C::Blue, 600, 0.27, +1}, {"2D n = 5/2 (Vermilion)", C::Vermilion, 2000, 0.3, +1},
         {"1D n = 6 (Green)", C::Green, 1200, 0.5, +1}, {"2D n = 6 (Orange)", C::Orange, 1000, 0.3, +1}},
        {{"n = 5/2 ratios (Vermilion)", C::Vermilion, 700, 0.5, 0}, {"n = 6 ratios (Orange)", C::Orange, 500, 0.5, 0}}}},
      {"slopes",  // four markers per colour (594, 896; 786, 1006 px): no span to speak of
       {{{"1D (Blue)", C::Blue, 200, 0.01, 0}, {"2D (Vermilion)", C::Vermilion, 300, 0.01, 0}},
        {{"1D (Blue)", C::Blue, 260, 0.01, 0}, {"2D (Vermilion)", C::Vermilion, 330, 0.01, 0}}}},
      {"noise_2d",
       {{{"x = 1e-12, tall (Blue)", C::Blue, 150, 0.5, 0}, {"x = 1e-6, tall (Green)", C::Green, 130, 0.5, 0}},
        {{"c change (Blue)", C::Blue, 220, 0.1, 0}, {"c change (Green)", C::Green, 190, 0.13, 0}},
        {{"amplitude change (Blue)", C::Blue, 170, 0.1, 0}, {"amplitude change (Green)", C::Green, 180, 0.13, 0}}}},
      {"fig9_noise",
       {{{"x = 1e-12 (Vermilion)", C::Vermilion, 40, 0.1, 0}, {"x = 1e-6 (Green)", C::Green, 1400, 0.3, 0}},
        {{"no noise (Blue)", C::Blue, 300, 0.12, 0}, {"x = 1e-12 (Vermilion)", C::Vermilion, 90, 0.01, 0}}}},
      {"mass_ratios",
       {{{"μ = 0.5 (Vermilion)", C::Vermilion, 240, 0.05, 0}, {"μ = 2 (Green)", C::Green, 120, 0.05, 0}},
        {{"μ = 0.1 (Blue)", C::Blue, 180, 0.05, 0}, {"μ = 2 (Green)", C::Green, 130, 0.05, 0}}}},
      {"columns_3d",  // (a) c(z) in 3D, (c) A/A0 against ε, (b) c/z^(1/6) by dimension. Measured (quick): (a) Blue
                      // 1205 px (span 0.27), Vermilion 4364; (c) Blue 330 (two markers, span 0.03); (b) Green 3826,
                      // Orange 3433, Blue 1539 (spans ≥ 0.3, 0.3, 0.2)
       {{{"n = 5/2 (Blue)", C::Blue, 400, 0.18, 0}, {"n = 6 (Vermilion)", C::Vermilion, 1400, 0.2, 0}},
        {{"A/A0 means (Blue)", C::Blue, 110, 0.01, 0}},
        {{"1D (Green)", C::Green, 1200, 0.2, 0}, {"2D (Orange)", C::Orange, 1100, 0.2, 0}, {"3D (Blue)", C::Blue, 500, 0.13, 0}}}},
  };
  for (const auto& [key, expect] : figs) {
    INFO(key);
    REQUIRE(j["figures"].contains(key));
    const P::Image im = P::load(quick().dir / j["figures"][key]["file"].get<std::string>());
    const auto missing = check_plot(im, expect);
    INFO(joined(missing));
    CHECK(missing.empty());
  }
}

TEST_CASE("figures --quick: the column pictures (Figs. 1, 10) show grains, force chains and a colour bar in every column, void rings only in the void columns, pale heavy grains of the same size only in the mass-defect column") {
  const json& j = figures_json();
  const P::Image f1 = load_figure(1), f10 = load_figure(10);
  if (j["figures"]["fig1"]["drawn_by"] == "grainpulse renderer") {
    const auto m1 = check_columns(f1, {{false, false}, {true, false}, {true, false}});
    INFO("Fig. 1:" << joined(m1));
    CHECK(m1.empty());
  } else {  // PLplot discs: SkyBlue / Blue / Vermilion by static load, voids as Grey outlines
    const auto m1 = check_discs(f1, {{0, 0.01}, {0.03, 0.6}, {0.03, 0.6}});
    INFO("Fig. 1 (PLplot):" << joined(m1));
    CHECK(m1.empty());
  }
  if (j["figures"]["fig10"]["drawn_by"] == "grainpulse renderer") {
    const auto m10 = check_columns(f10, {{false, false}, {false, true}});
    INFO("Fig. 10:" << joined(m10));
    CHECK(m10.empty());
  } else {  // PLplot discs: defect mass Blue, pristine SkyBlue; half the grains are defects in (b)
    const auto m10 = check_discs(f10, {{0, 0.01}, {0.3, 0.7}});
    INFO("Fig. 10 (PLplot):" << joined(m10));
    CHECK(m10.empty());
  }
}

// The static-load map (PLplot discs, top 28 rows): the pristine column has no grain outside
// 0.7–1.3 of its row's mean load (figures.json: 0 over the whole column); the void columns have
// 13.9 % / 34.4 % of their grains outside it over the whole column, and the picture's top rows
// mark 8.9 % / 28.7 % of the disc pixels (measured): band 3–60 %.
TEST_CASE("figures --quick: the static-load map beside Fig. 1 marks no grain of the pristine column and 3–60 % of the void columns' grains as under- or over-loaded") {
  const json& j = figures_json();
  // Without render/ the load map is Fig. 1 itself (load_map_file = file): the same PLplot discs.
  const fs::path p = quick().dir / j["figures"]["fig1"]["load_map_file"].get<std::string>();
  const P::Image im = P::load(p);
  REQUIRE(!im.empty());
  const auto& cols = j["figures"]["fig1"]["columns"];
  REQUIRE(cols.size() == 3);
  CHECK(cols[0]["grains_under_0.7_load"].get<double>() + cols[0]["grains_over_1.3_load"].get<double>() == 0.0);
  const auto missing = check_discs(im, {{0, 0.01}, {0.03, 0.6}, {0.03, 0.6}});
  INFO(joined(missing));
  CHECK(missing.empty());
}

// The checkers themselves: on a blank page, on a plot whose data were erased (frame, ticks, labels
// and legend kept — the legend alone holds every data colour), and on column pictures whose columns
// were emptied (frames and colour bars kept), each must report what is missing.
TEST_CASE("figures --quick: the figure picture checks fail on blank images, on a plot with only its frame and legend, and on column pictures with empty columns") {
  (void)figures_json();
  for (P::Rgb page : {P::colours::White, P::colours::Black, P::Rgb{12, 13, 18}}) {
    const P::Image blank = P::filled(1400, 1000, page);
    for (int fig : {2, 3, 5, 7, 8, 9, 11}) CHECK_FALSE(check_plot(blank, expected_plot(fig)).empty());
    CHECK_FALSE(check_columns(blank, {{false, false}, {true, false}, {true, false}}).empty());
    CHECK_FALSE(check_discs(blank, {{0, 0.01}, {0.03, 0.6}, {0.03, 0.6}}).empty());
  }
  for (int fig : {3, 7, 9}) {
    P::Image im = load_figure(fig);
    REQUIRE(check_plot(im, expected_plot(fig)).empty());
    const Boxes b = plot_boxes(im);
    REQUIRE(!b.inner.empty());  // the legend box
    long legend_colour = 0;
    const auto expect = expected_plot(fig);
    for (const auto& e : expect.front()) legend_colour += P::census(im, b.inner.front(), P::near(e.colour)).count;
    CHECK(legend_colour > 0);  // a check that did not exclude the legend would be fooled
    for (const auto& box : b.panels)
      for (int y = box.y0 + 12; y <= box.y1 - 12; ++y)
        for (int x = box.x0 + 12; x <= box.x1 - 12; ++x) {
          bool legend = false;
          for (const auto& l : b.inner) legend = legend || l.inside(x, y);
          if (!legend) im.set(x, y, P::colours::White);
        }
    const auto missing = check_plot(im, expected_plot(fig));
    INFO("Fig. " << fig << " with its data erased:" << joined(missing));
    CHECK_FALSE(missing.empty());
  }
  const json& j = figures_json();
  {  // the static-load map with its discs emptied (fills painted white, rims and outlines kept)
    P::Image im = P::load(quick().dir / j["figures"]["fig1"]["load_map_file"].get<std::string>());
    REQUIRE(check_discs(im, {{0, 0.01}, {0.03, 0.6}, {0.03, 0.6}}).empty());
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        for (P::Rgb c : {P::colours::SkyBlue, P::colours::Blue, P::colours::Vermilion})
          if (P::near(c)(im.at(x, y))) im.set(x, y, P::colours::White);
    const auto missing = check_discs(im, {{0, 0.01}, {0.03, 0.6}, {0.03, 0.6}});
    INFO("load map with empty discs:" << joined(missing));
    CHECK(missing.size() >= 3);
  }
  if (j["figures"]["fig1"]["drawn_by"] == "grainpulse renderer") {
    P::Image im = load_figure(1);
    REQUIRE(check_columns(im, {{false, false}, {true, false}, {true, false}}).empty());
    for (const auto& f : column_frames(im))
      for (int y = f.y0 + 1; y < f.y1; ++y)
        for (int x = f.x0 + 1; x < f.x1; ++x) im.set(x, y, {42, 45, 55});  // the column's empty background
    const auto missing = check_columns(im, {{false, false}, {true, false}, {true, false}});
    INFO("Fig. 1 with empty columns:" << joined(missing));
    CHECK(missing.size() >= 5);  // grains and chains in all three, rings in two
  }
}
