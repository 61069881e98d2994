// `grainpulse figures --quick`: the headline numbers of figures.json against the paper's and
// physics.md's predictions, each within a band that follows from what the quick set can measure
// (measured values and the reason for each width beside every band), and the figure PNGs
// checked for content: data colours inside the plot boxes, grains and force chains in the
// column pictures. The last test case feeds blank and emptied images to the same checkers.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "png_content.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
namespace P = gp::test::png;

namespace {

struct QuickFigures {
  fs::path dir;
  int rc = -1;
  json j;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One `grainpulse figures --quick` per grainpulse build, shared by the test cases of this file
// (ctest runs each case in its own process; the run costs 10–20 s). The output folder carries a
// stamp of the binary (size and modification time), written after the run; a case finding the
// stamp of the current binary reads that output, any other rebuilds it. A lock file serialises
// cases run in parallel (ctest -j).
QuickFigures run_or_reuse() {
  QuickFigures q;
  q.dir = GP_FIGURES_QUICK_DIR;
  fs::create_directories(q.dir.parent_path());
  const std::string lock = q.dir.string() + ".lock";
  const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR, 0644);
  if (fd >= 0) ::flock(fd, LOCK_EX);
  const fs::path bin = GP_BINARY;
  const std::string stamp = std::to_string(fs::file_size(bin)) + " " +
                            std::to_string(fs::last_write_time(bin).time_since_epoch().count());
  const bool fresh = fs::exists(q.dir / "stamp") && slurp(q.dir / "stamp") == stamp && fs::exists(q.dir / "rc");
  if (!fresh) {
    fs::remove_all(q.dir);
    const int status = std::system((bin.string() + " figures --quick --quiet --out " + q.dir.string()).c_str());
    q.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ofstream(q.dir / "rc") << q.rc;
    std::ofstream(q.dir / "stamp") << stamp;
  } else {
    q.rc = std::stoi(slurp(q.dir / "rc"));
  }
  if (fd >= 0) ::flock(fd, LOCK_UN), ::close(fd);
  if (fs::exists(q.dir / "figures.json")) {
    std::ifstream in(q.dir / "figures.json");
    q.j = json::parse(in);
  }
  return q;
}

const QuickFigures& quick() {
  static const QuickFigures q = run_or_reuse();
  return q;
}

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
// inferno map, voids as rings (150, 152, 168), heavy grains with thick dark rings (~(6, 6, 10)),
// and an inferno colour bar right of each column.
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
    const long grains = P::census(im, f, P::near({62, 66, 80}, 6)).count;
    const long chains = P::census(im, f, [](P::Rgb p) { return saturated(p) && !frame_blue(p); }).count;
    const long rings = P::census(im, f, P::near({150, 152, 168}, 6)).count;
    const long heavy = P::census(im, f, P::near({6, 6, 10}, 6)).count;
    // Measured (quick set): grain fill 25–51 % of the frame, force chains 12–31 %, void rings
    // 1837 / 4550 px at ε = 5 / 12.5 % and none in the pristine column, heavy rings 42 000 px at
    // mass fraction 0.5 and none without defects.
    if (grains < 0.15 * area) missing.push_back(where + "grain fill covers " + std::to_string(grains / area) + " of the frame, expected ≥ 0.15");
    if (chains < 0.05 * area) missing.push_back(where + "force chains cover " + std::to_string(chains / area) + " of the frame, expected ≥ 0.05");
    if (expect[i].voids && rings < 400) missing.push_back(where + std::to_string(rings) + " void-ring pixels, expected ≥ 400");
    if (!expect[i].voids && rings > 50) missing.push_back(where + std::to_string(rings) + " void-ring pixels in a column without voids");
    if (expect[i].heavy && heavy < 5000) missing.push_back(where + std::to_string(heavy) + " heavy-grain ring pixels, expected ≥ 5000");
    if (!expect[i].heavy && heavy > 100) missing.push_back(where + std::to_string(heavy) + " heavy-grain ring pixels in a column without mass defects");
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

std::vector<PanelExpect> expected_plot(int fig) {
  switch (fig) {
    case 2:  // measured: t = 4 Green 1639 px span 0.54, t = 2 Vermilion 948, t = 1 Blue 586
      return {{{"t = 4 (Green)", C::Green, 500, 0.35, 0}, {"t = 2 (Vermilion)", C::Vermilion, 300, 0.15, 0}, {"t = 1 (Blue)", C::Blue, 200, 0.07, 0}}};
    case 3:
    case 4:
      return {kSpeed1d};
    case 5:
    case 6:
      return {kSpeed2d};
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
    case 9: {  // measured (a): 1045–3598 px per ε, spans 0.79–0.83; (b): Blue 1054 span 0.86, Vermilion (1 − 1.2ε) 340
      PanelExpect a;
      for (auto [n, c] : {std::pair{"ε = 0 (Blue)", C::Blue}, {"ε = 2.5 % (Vermilion)", C::Vermilion}, {"ε = 5 % (Green)", C::Green},
                          {"ε = 7.5 % (Orange)", C::Orange}, {"ε = 10 % (Purple)", C::Purple}, {"ε = 12.5 % (SkyBlue)", C::SkyBlue}})
        a.push_back({n, c, 300, 0.5, +1});
      return {a, {{"A/A0 points and fit (Blue)", C::Blue, 350, 0.5, +1}, {"1 − 1.2ε (Vermilion)", C::Vermilion, 100, 0.3, 0}}};
    }
    case 11: {  // measured: 1139–3769 px per fraction, spans 0.39–0.78
      PanelExpect p = {{"f = 0 (Blue)", C::Blue, 350, 0.25, +1}, {"f = 0.25 (Vermilion)", C::Vermilion, 350, 0.25, +1},
                       {"f = 0.5 (Green)", C::Green, 350, 0.25, +1}};
      return {p, p};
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
// (−0.0023); 2D n = 6: 0.39558 (−0.0044). The nominal fit errors (1e-4–3e-4) are not the precision:
// the slope moves with the fit start (z = 80 / 130: ±0.0003 in 1D, ±0.0005 in 2D) and with the kick
// (v = 0.005 / 0.02 give +0.0007 / −0.0024 from the prediction for 1D n = 5/2, −0.0010 / −0.0051 for
// 1D n = 6, +0.0004 / −0.0058 for 2D n = 5/2, −0.0026 / −0.0084 for 2D n = 6), because a v = 0.01
// kick is not yet weak near z = 100 (c/c0 − 1 = +0.07 % (n = 5/2) … +0.7 % (n = 6) at z = 100,
// falling with depth) — a one-sided bias, below the prediction; the 2D lattice adds its own −0.0004
// (n = 5/2) / −0.001 (n = 6): the long-wave c0(z) of physics.md fitted over z = 100–440. The full set
// (z = 100–8000 / 100–1500) measures −0.0014 (1D n = 6) and −0.0033 (2D n = 6).
// Bands: symmetric where the bias is small against them, one-sided room for the known low bias at
// n = 6 in 2D; every band is narrower than 0.01, so a prediction 0.01 off in either direction fails.
TEST_CASE("figures --quick: weak-pulse slope of c(z) is (n−2)/(2(n−1)) within ±0.0015 (1D, n = 5/2), ±0.003 (2D, n = 5/2), ±0.005 (1D, n = 6), −0.007/+0.003 (2D, n = 6)") {
  const json& j = figures_json();
  struct Band {
    const char* key;
    double n, below, above;
  };
  for (const Band& b : {Band{"slope_1d_n2.5", 2.5, 0.0015, 0.0015}, Band{"slope_2d_n2.5", 2.5, 0.003, 0.003},
                        Band{"slope_1d_n6", 6.0, 0.005, 0.005}, Band{"slope_2d_n6", 6.0, 0.007, 0.003}}) {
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
TEST_CASE("figures --quick: 1D weak-pulse c(z) at z = 100, 300, 1000 is the long-wave c0 = sqrt(a n (n−1) δ^(n−2)) from the sum rule, to 0.3 % (n = 5/2) and 1 % (n = 6)") {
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
}

// One placement per ε (seed 1), exponent held at 1/6, fit z = 20–220 of 300 rows. Measured: A/A0 =
// −0.259 + 1.265 (1 − ε), R² = 0.9933, i.e. k = 1.265. Over eight placements (test_void_prefactor,
// same columns, seeds 1–8) k = 1.234 with a scatter σ_seed = 0.030 per placement and R² ≥ 0.991, so
// a single placement decides between the paper's 1.0 and the independent 1.2: both bands are
// 3 σ_seed = 0.09 wide, and 1.0 lies 6.7 σ_seed below 1.2. The free-exponent protocol (the paper's,
// written as free_exponent_linear_fit) scatters by σ_seed = 0.15 per placement: one placement cannot
// decide it, and it is not asserted here (test_void_prefactor does, over eight placements).
// Relaxation: residual kinetic energy 1e-18 … 3e-17 over 40 relaxed columns, against a pulse energy
// of 5e-5: the band 1e-15 keeps a factor 30 for the worst column.
TEST_CASE("figures --quick, Fig. 9 (one placement per ε): A/A0 is linear in 1 − ε (R² > 0.98) and A/A0 = 1 − kε with the exponent held at 1/6 has k within 3σ_seed of 1.2 and more than 3σ_seed above the paper's 1.0") {
  const json& j = figures_json();
  const auto& vp = j["void_prefactor"];
  REQUIRE(vp["eps"].size() == 6);
  const double k = get(vp["linear_fit"], "slope"), r2 = get(vp["linear_fit"], "r2");
  const double sigma_seed = 0.030;
  INFO("A/A0 = " << vp["linear_fit"]["intercept"] << " + " << k << " (1 − ε), R² = " << r2 << "; free exponent: k = "
                 << vp["free_exponent_linear_fit"]["slope"] << " (not decided by one placement)");
  CHECK(r2 > 0.98);
  CHECK(std::fabs(k - 1.2) < 3 * sigma_seed);
  CHECK(k - 1.0 > 3 * sigma_seed);
  CHECK(std::isfinite(get(vp["free_exponent_linear_fit"], "slope")));
  // The actual void fractions (measured 0.0247 … 0.1237: whole voids per block of rows) meet the nominal ones to 0.002.
  const std::vector<double> nominal{0.0, 0.025, 0.05, 0.075, 0.10, 0.125};
  for (std::size_t i = 0; i < nominal.size(); ++i) CHECK(std::fabs(vp["eps"][i].get<double>() - nominal[i]) < 0.002);
  REQUIRE(vp["relaxation"].size() == 5);
  for (const auto& r : vp["relaxation"]) {
    INFO("ε = " << r["void_fraction"] << ": residual KE " << r["residual_ke_watch"]);
    CHECK_FALSE(r["void_closed"].get<bool>());
    CHECK_FALSE(r["reorganised"].get<bool>());
    CHECK(r["residual_ke_watch"].get<double>() < 1e-15);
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

TEST_CASE("figures --quick: the column pictures (Figs. 1, 10) show grains, force chains and a colour bar in every column, void rings only in the void columns, heavy-grain rings only in the mass-defect column") {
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
TEST_CASE("figure picture checks fail on blank images, on a plot with only its frame and legend, and on column pictures with empty columns") {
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
