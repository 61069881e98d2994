// Figs. 3–6: pulse speed c(z) in pristine columns, weak and strong kicks, with the predicted scaling
// c ∝ z^([1 − 1/(n−1)]/2) drawn through the weak data and the long-wave c0(z) beside it; below, the
// weak data and the fit relative to c0, where the two lines the top panel overlays come apart.
//
// Also the two comparisons the paper's figures leave to the reader: 1D and 2D speeds in the same
// unit of distance (the paper's "2D ≈ 1D" compares grains per time with rows per time), and the
// weak-pulse slope for n = 5/2, 3, 6, 10 against (n − 2)/(2(n − 1)).
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/scaling_fits.hpp"
#include "figures/catalogue.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

namespace {

// The model's unit of time: m = r_c = 1 and g = 0.01, so τ is the time in which gravity changes a
// speed by 0.01 r_c/τ. Every axis and caption names it.
constexpr const char* kTimeUnit = "τ";
const char* const kTimeUnitNote = "τ: the model's time unit (m = r#dc#u = 1, g = 0.01 r#dc#u/τ#u2#d)";

std::string n_label(double n) { return n == 2.5 ? "5/2" : fmt::format("{:g}", n); }

std::string exponent_label(double n, double p) {
  if (n == 2.5) return "1/6";
  if (n == 3) return "1/4";
  if (n == 6) return "2/5";
  if (n == 10) return "4/9";
  return fmt::format("{:.3g}", p);
}

// c0(z) of a run as a dashed line with open circles every quarter decade, so that it stays visible
// where the fit line lies on it.
plot::Series c0_series(const Simulation& s, double z0, double z1, double scale, const std::string& label) {
  plot::Series c0;
  c0.label = label;
  c0.colour = plot::Grey;
  c0.line_style = 2;
  c0.line_width = 2.5;
  c0.style = plot::Style::LineMarkers;
  c0.marker = "○";
  c0.marker_scale = 0.8;
  const int n = std::max(2, int(std::ceil(4 * std::log10(z1 / z0))));
  for (int i = 0; i <= n; ++i) {
    const double z = z0 * std::pow(z1 / z0, double(i) / n);
    c0.x.push_back(z);
    c0.y.push_back(scale * s.c0_at_depth(z));
  }
  return c0;
}

// Vertical geometry of a pristine column at rest, from its ground-state heights: how far below the
// surface grain (row) the grain (row) at depth z sits, in r_c, and the local grain (row) spacing.
// In 1D the spacing is r_c − δ(z); in 2D it is the row spacing h = sqrt((r_c − δ)² − r_c²/4)
// (physics.md), ≈ (√3/2) r_c = 0.866 r_c, less by the compaction.
struct Vertical {
  std::vector<double> below;  // below[z] for integer depths z = 0 … rows − 1
  explicit Vertical(const ColumnModel& m) {
    const double top = m.z0[std::size_t(m.rows - 1) * m.width];
    for (int z = 0; z < m.rows; ++z) below.push_back(top - m.z0[std::size_t(m.row_of_depth(z)) * m.width]);
  }
  double distance(double z) const {
    const int i = std::clamp(int(std::floor(z)), 0, int(below.size()) - 2);
    return below[i] + (z - i) * (below[i + 1] - below[i]);
  }
  double spacing(double z) const {
    const int i = std::clamp(int(std::lround(z)), 1, int(below.size()) - 2);
    return 0.5 * (below[i + 1] - below[i - 1]);
  }
  double depth_at(double distance_below) const {  // inverse of distance(): `below` increases with z
    const auto it = std::lower_bound(below.begin(), below.end(), distance_below);
    if (it == below.begin()) return 0.0;
    if (it == below.end()) return double(below.size() - 1);
    const int i = int(it - below.begin()) - 1;
    return i + (distance_below - below[i]) / (below[i + 1] - below[i]);
  }
};

}  // namespace

FigureResult figure_speed(int fig, int dim, double n, const FigureConfig& cfg, const RunSet& runs,
                          const std::filesystem::path& dir) {
  FigureResult out;
  out.key = fmt::format("fig{}", fig);
  out.file = fmt::format("fig{}_c_vs_z_{}d_n{}.png", fig, dim, n);
  const Simulation& weak = runs.sim(speed_run(dim, n, kWeakV));
  const auto fit = weak.fit();
  const double p = weak.predicted_slope();
  const double from = weak.scene().analysis.fit_from, to = std::min(weak.scene().analysis.fit_to, fit.to);
  std::vector<double> z, c;
  profile_in_range(weak, from, to, z, c);
  const auto A = prefactor_at_fixed_exponent(z, c, p);
  const std::string unit = dim == 1 ? "grains" : "rows";

  plot::Panel panel;
  panel.vx0 = 0.12, panel.vx1 = 0.95, panel.vy0 = 0.48, panel.vy1 = 0.92;
  panel.logx = panel.logy = true;
  panel.xlabel = fmt::format("depth z ({} below the surface)", unit);
  panel.ylabel = fmt::format("pulse speed c ({} per {})", unit, kTimeUnit);
  panel.title = fmt::format("Fig. {}: c(z), {}D{}, n = {}, a = {:g}", fig, dim,
                            dim == 2 ? fmt::format(" (W = 8, {} rows)", weak.model().rows) : std::string(), n_label(n), speed_a(n));
  panel.series.push_back(speed_points(weak, fmt::format("v#dimpact#u = {:g} r#dc#u/{} (weak)", kWeakV, kTimeUnit), plot::Blue, marker(0)));
  const auto& strong_v = dim == 1 ? cfg.strong_v_1d : cfg.strong_v_2d;
  json strong = json::array();
  int k = 1;
  for (double v : strong_v) {
    const auto& name = speed_run(dim, n, v);
    if (!runs.ok(name)) {
      strong.push_back({{"v_impact", v}, {"error", runs.at(name).error}});
      continue;
    }
    const Simulation& s = runs.sim(name);
    panel.series.push_back(speed_points(s, fmt::format("v#dimpact#u = {:g}{}", v, dim == 2 ? fmt::format(" ({} rows)", s.model().rows) : ""),
                                        plot::nth_colour(k), marker(k)));
    json xi = json::array();
    for (double zz : {10.0, 100.0, 1000.0})
      if (zz < 0.8 * s.front_depth()) {
        const double cs = s.speed_at(zz).c, cw = weak.speed_at(zz).c;
        xi.push_back({{"z", zz}, {"c_strong", num(cs)}, {"c_weak", num(cw)}, {"xi", num(cs / cw - 1)}});
      }
    strong.push_back({{"v_impact", v}, {"rows", s.model().rows}, {"xi", xi}, {"energy_drift", s.stats().energy_drift_max},
                      {"sideways_ke_max", s.stats().sideways_ke_max}});
    ++k;
  }
  const double zlo = weak.speed_profile().empty() ? from : weak.speed_profile().front().depth;
  const double zhi = weak.front_depth();
  panel.series.push_back(power_line(A.A, p, zlo, zhi, fmt::format("A z#u{}#d (predicted exponent)", exponent_label(n, p)), plot::Black));
  panel.series.push_back(c0_series(weak, zlo, zhi, 1.0,
                                   dim == 1 ? "c#d0#u(z) = r#dc#u sqrt(k(δ(z))/m), long-wave theory" : "c#d0#u(z), plane wave (physics.md)"));
  // Enough decimals that the uncertainty shows (one significant digit of it), at least four.
  const int decimals = std::clamp(int(std::ceil(-std::log10(std::max(fit.slope_err, 1e-12)))), 4, 8);
  panel.notes = {fmt::format("weak: slope {:.{}f} ± {:.{}f} over z = {:g}–{:g}", fit.slope, decimals, fit.slope_err, decimals,
                             fit.from, fit.to),
                 fmt::format("predicted [1 − 1/(n−1)]/2 = {:.4f}", p),
                 fmt::format("prefactor A = {:.4g} (exponent held at the prediction)", A.A)};
  panel.room_top = 0.45;  // the legend sits above the data, not on the strong-kick points

  // Below: the weak pulse and the fit line relative to c0 — the top panel draws them on top of each other.
  plot::Panel rel;
  rel.vx0 = panel.vx0, rel.vx1 = panel.vx1, rel.vy0 = 0.135, rel.vy1 = 0.365;
  rel.logx = true;
  rel.xlabel = panel.xlabel;
  rel.ylabel = "c / c#d0#u − 1 (%)";
  rel.text_scale = 0.9;
  {
    plot::Series pts;
    pts.style = plot::Style::Markers;
    pts.colour = plot::Blue;
    pts.marker = marker(0);
    pts.label = "measured c / c#d0#u";
    plot::Series line, zero;
    line.colour = plot::Black;
    line.label = "A z#up#d / c#d0#u";
    zero.colour = plot::Grey;
    zero.line_style = 2;
    // From half the fit's start: shallower, the kick is not yet weak (c/c0 − 1 of several %) and
    // would set the scale, hiding the 0.1 % departures at depth.
    for (const auto& sp : weak.speed_profile()) {
      if (!std::isfinite(sp.c) || !(sp.c0 > 0) || sp.depth < 0.5 * from) continue;
      pts.x.push_back(sp.depth), pts.y.push_back(100.0 * (sp.c / sp.c0 - 1.0));
      line.x.push_back(sp.depth), line.y.push_back(100.0 * (A.A * std::pow(sp.depth, p) / sp.c0 - 1.0));
    }
    zero.x = {0.5 * from, zhi}, zero.y = {0.0, 0.0};
    zero.label = "c#d0#u(z)";
    rel.series = {zero, line, pts};
    rel.legend_at = plot::Panel::Corner::TopRight;
    rel.room_top = 0.6;
  }
  json ratios = json::array();
  for (double zz : {100.0, 300.0, 1000.0, 3000.0}) {
    if (zz > 0.8 * weak.front_depth()) continue;
    const auto sp = weak.speed_at(zz);
    ratios.push_back({{"z", zz}, {"c", num(sp.c)}, {"c0", sp.c0}, {"c_over_c0", num(sp.c / sp.c0)},
                      {"fit_over_c0", A.A * std::pow(zz, p) / sp.c0}});
  }
  plot::Figure f;
  f.height = 1000;
  f.panels = {panel, rel};
  f.caption = fmt::format("grainpulse {} run{}; markers: fastest {} tracked; c = median secant slope of the front track;\n"
                          "below: c and the fit line relative to c#d0#u(z); {}",
                          dim == 1 ? "1D" : "2D", cfg.quick ? " (--quick: small column)" : "", dim == 1 ? "grain" : "row", kTimeUnitNote);
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file},
                 {"rows", weak.model().rows},
                 {"units", {{"depth", unit}, {"speed", fmt::format("{} per τ (m = r_c = 1, g = 0.01 r_c/τ²)", unit)}}},
                 {"slope", {{"measured", fit.slope}, {"err", fit.slope_err}, {"predicted", p}}},
                 {"fit_range", {fit.from, fit.to}},
                 {"fit_points", fit.points},
                 {"prefactor_fixed_exponent", {{"A", A.A}, {"err", A.A_err}}},
                 {"c_over_c0", ratios},
                 {"strong", strong},
                 {"paper", {{"slope", p}, {"claim", "c ∝ z^([1 − 1/(n−1)]/2) for weak pulses; strong pulses depart at small z"}}}};
  if (dim == 2)
    out.numbers["symmetry"] = {{"sideways_ke_max", weak.stats().sideways_ke_max},
                               {"symmetry_broken_time", weak.stats().symmetry_broken_time}};
  return out;
}

FigureResult figure_speed_same_units(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "speed_1d_vs_2d";
  out.file = "speed_1d_vs_2d_same_units.png";
  plot::Panel a, b;
  a.vx0 = 0.08, a.vx1 = 0.48, b.vx0 = 0.58, b.vx1 = 0.97;
  a.vy0 = b.vy0 = 0.22, a.vy1 = b.vy1 = 0.88;
  a.logx = a.logy = true, b.logx = true;
  a.xlabel = b.xlabel = "distance below the surface D (r#dc#u)";
  a.ylabel = fmt::format("pulse speed c (r#dc#u per {})", kTimeUnit);
  a.title = "(a) weak pulses in the same units";
  b.ylabel = "c#d2D#u / c#d1D#u";
  b.title = "(b) 2D over 1D at the same depth";
  a.legend_at = plot::Panel::Corner::TopLeft;
  a.room_top = 0.3;
  b.legend_at = plot::Panel::Corner::BottomRight;
  b.room_bottom = 2.0;
  json per_n = json::array();
  int k = 0;
  for (double n : {2.5, 6.0}) {
    if (!runs.ok(speed_run(1, n, kWeakV)) || !runs.ok(speed_run(2, n, kWeakV))) continue;
    const Simulation& s1 = runs.sim(speed_run(1, n, kWeakV));
    const Simulation& s2 = runs.sim(speed_run(2, n, kWeakV));
    const Vertical v1(s1.model()), v2(s2.model());
    // c in r_c per τ against D: a grain's (row's) speed times the local grain (row) spacing.
    for (const auto* s : {&s1, &s2}) {
      const Vertical& v = s == &s1 ? v1 : v2;
      const int dim = s == &s1 ? 1 : 2;
      plot::Series pts;
      pts.style = plot::Style::Markers;
      pts.colour = plot::nth_colour(k);
      pts.marker = marker(k);
      pts.label = fmt::format("{}D, n = {}", dim, n_label(n));
      plot::Series c0;
      c0.colour = pts.colour;
      c0.line_style = 2;
      for (const auto& sp : s->speed_profile()) {
        if (!std::isfinite(sp.c)) continue;
        pts.x.push_back(v.distance(sp.depth)), pts.y.push_back(sp.c * v.spacing(sp.depth));
        c0.x.push_back(v.distance(sp.depth)), c0.y.push_back(sp.c0 * v.spacing(sp.depth));
      }
      a.series.push_back(pts), a.series.push_back(c0);
      ++k;
    }
    // The ratio at equal D (same units) and at equal z (the figures' own units: rows/τ over grains/τ).
    const double D_max = 0.95 * std::min(v1.distance(s1.front_depth()), v2.distance(s2.front_depth()));
    plot::Series same, same_c0, native;
    same.style = plot::Style::Markers;
    same.colour = plot::nth_colour(k - 1);
    same.marker = marker(k - 1);
    same.label = fmt::format("n = {}: same D, measured", n_label(n));
    same_c0.colour = same.colour;
    same_c0.label = fmt::format("n = {}: same D, c#d0#u", n_label(n));
    native.colour = same.colour;
    native.line_style = 3;
    native.label = fmt::format("n = {}: same z, rows/τ over grains/τ", n_label(n));
    json table = json::array();
    for (double D : log_spaced_depths(100, D_max, 8)) {
      const double z1 = v1.depth_at(D), z2 = v2.depth_at(D);
      const auto p1 = s1.speed_at(z1), p2 = s2.speed_at(z2);
      const double c1 = p1.c * v1.spacing(z1), c2 = p2.c * v2.spacing(z2);
      const double c01 = p1.c0 * v1.spacing(z1), c02 = p2.c0 * v2.spacing(z2);
      same.x.push_back(D), same.y.push_back(c2 / c1);
      same_c0.x.push_back(D), same_c0.y.push_back(c02 / c01);
      const double z_same = D;  // native units: the same number of grains and rows above
      native.x.push_back(D), native.y.push_back(s2.speed_at(z_same).c / s1.speed_at(z_same).c);
      table.push_back({{"D", D}, {"z_1d", z1}, {"z_2d", z2}, {"row_spacing_2d", v2.spacing(z2)}, {"grain_spacing_1d", v1.spacing(z1)},
                       {"c_1d", num(c1)}, {"c_2d", num(c2)}, {"ratio", num(c2 / c1)}, {"ratio_c0", c02 / c01},
                       {"ratio_native_units_same_z", num(s2.speed_at(z_same).c / s1.speed_at(z_same).c)}});
    }
    b.series.push_back(same), b.series.push_back(same_c0), b.series.push_back(native);
    // Long-wave theory with the uncompacted geometry (θ = 30°, h = (√3/2) r_c): at the same D the 2D
    // column carries z2 = D/h rows, and each of a grain's two bonds f2 = m g z2/√3 against the chain's
    // f1 = m g D, so f2/f1 = 2/3; K = 2 k cos²θ = (3/2) k and k ∝ f^(2p); with the row spacing,
    // c_2D/c_1D = h sqrt(3/2) (2/3)^p = (3/(2√2)) (2/3)^p. At the same z (the figures' units) f2/f1 = 1/√3.
    const double p = (n - 2.0) / (2.0 * (n - 1.0));
    per_n.push_back({{"n", n}, {"a", speed_a(n)}, {"table", table},
                     {"long_wave_same_D", 3.0 / (2.0 * std::sqrt(2.0)) * std::pow(2.0 / 3.0, p)},
                     {"long_wave_same_z", std::sqrt(1.5) * std::pow(3.0, -p / 2.0)}});
  }
  {
    plot::Series one;
    one.colour = plot::Black;
    one.line_style = 2;
    one.line_width = 1.0;
    if (!b.series.empty()) one.x = {b.series.front().x.front(), b.series.front().x.back()}, one.y = {1.0, 1.0};
    b.series.insert(b.series.begin(), one);
  }
  b.notes = {"long-wave theory, p = (n − 2)/(2(n − 1)):", "same D: (3/(2√2)) (2/3)#up#d; same z: sqrt(3/2) 3#u−p/2#d"};
  b.notes_at = plot::Panel::Corner::TopLeft;
  b.room_top = 0.35;
  a.notes = {"dashed: c#d0#u(z) × local spacing", "1D: grain spacing r#dc#u − δ; 2D: row spacing", "h = sqrt((r#dc#u − δ)#u2#d − r#dc#u#u2#d/4) ≈ 0.866 r#dc#u"};
  plot::Figure f;
  f.width = 1400, f.height = 720;
  f.panels = {a, b};
  f.caption = fmt::format("Figs. 3–6 in one unit of distance (r#dc#u, the grain diameter): speeds in r#dc#u per {} (1D grains/τ × grain spacing, "
                          "2D rows/τ × row spacing),\ndepth D below the surface grain (row){}; {}",
                          kTimeUnit, cfg.quick ? " (--quick: small columns)" : "", kTimeUnitNote);
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file},
                 {"units", "speeds in r_c per τ, depth D in r_c below the surface grain (row); τ: m = r_c = 1, g = 0.01 r_c/τ²"},
                 {"by_n", per_n},
                 {"paper", "Figs. 5, 6: \"very little difference between Figs. 5 and 3\" (6 and 4) — in rows against grains"}};
  return out;
}

FigureResult figure_slopes(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "slopes";
  out.file = "slopes_vs_n_1d_2d.png";
  std::vector<double> ns{2.5, 6.0};
  ns.insert(ns.end(), cfg.extra_slope_n.begin(), cfg.extra_slope_n.end());
  std::sort(ns.begin(), ns.end());
  plot::Panel a, b;
  a.vx0 = 0.08, a.vx1 = 0.48, b.vx0 = 0.58, b.vx1 = 0.97;
  a.vy0 = b.vy0 = 0.20, a.vy1 = b.vy1 = 0.88;
  a.xlabel = b.xlabel = "contact exponent n  (V = a δ#un#d)";
  a.ylabel = "slope of log c against log z";
  a.title = "(a) weak-pulse slope and (n − 2)/(2(n − 1))";
  b.ylabel = "measured − predicted slope";
  b.title = "(b) departure from the prediction";
  a.legend_at = plot::Panel::Corner::BottomRight;
  b.legend_at = plot::Panel::Corner::BottomLeft;
  b.room_bottom = 1.1;
  plot::Series theory;
  theory.colour = plot::Black;
  theory.label = "(n − 2)/(2(n − 1))";
  for (int i = 0; i <= 60; ++i) {
    const double n = 2.0 + 9.0 * i / 60.0;
    theory.x.push_back(n), theory.y.push_back((n - 2.0) / (2.0 * (n - 1.0)));
  }
  a.series.push_back(theory);
  plot::Series zero;
  zero.colour = plot::Grey, zero.line_style = 2;
  zero.x = {2.0, 11.0}, zero.y = {0.0, 0.0};
  b.series.push_back(zero);
  json table = json::array();
  plot::Series c0_dev;
  c0_dev.style = plot::Style::Markers;
  c0_dev.colour = plot::Black;
  c0_dev.marker = "◆";
  c0_dev.label = "2D: slope of c#d0#u(z) itself";
  for (int dim : {1, 2}) {
    plot::Series pts, dev, dev_deep;
    pts.style = dev.style = dev_deep.style = plot::Style::Markers;
    pts.colour = dev.colour = dev_deep.colour = dim == 1 ? plot::Blue : plot::Vermilion;
    pts.marker = dev.marker = marker(dim - 1);
    dev_deep.marker = marker(dim + 4);  // the open glyph
    pts.label = dev.label = fmt::format("{}D", dim);
    dev_deep.label = fmt::format("{}D, fit from z = 300", dim);
    for (double n : ns) {
      const auto& name = speed_run(dim, n, kWeakV);
      if (!runs.ok(name)) {
        table.push_back({{"dim", dim}, {"n", n}, {"a", speed_a(n)}, {"error", runs.at(name).error}});
        continue;
      }
      const Simulation& s = runs.sim(name);
      const auto fit = s.fit();
      const double p = (n - 2.0) / (2.0 * (n - 1.0));
      // The same data fitted from z = 300: a v = 0.01 kick is not yet weak near z = 100 (c/c0 − 1 > 0,
      // falling with depth), which biases the full-range slope low; a deeper start shows how much.
      std::vector<double> z, c;
      profile_in_range(s, 300, fit.to, z, c);
      const PowerLawFit deep = z.size() >= 3 ? fit_power_law(z, c) : PowerLawFit{NAN, NAN};
      // The long-wave c0(z)'s own slope over the same depths: exactly p in 1D (k ∝ load^(2p)); in 2D
      // the compaction tilts the bonds (sin θ = 1/(2 − 2δ)) and shortens the rows, so it is not a pure power.
      std::vector<double> zc, cc;
      for (const auto& sp : s.speed_profile())
        if (sp.depth >= fit.from * 0.999 && sp.depth <= fit.to * 1.001) zc.push_back(sp.depth), cc.push_back(sp.c0);
      const PowerLawFit c0fit = zc.size() >= 3 ? fit_power_law(zc, cc) : PowerLawFit{NAN, NAN};
      if (dim == 2) c0_dev.x.push_back(n - 0.12), c0_dev.y.push_back(c0fit.slope - p);
      pts.x.push_back(n + (dim == 1 ? -0.12 : 0.12)), pts.y.push_back(fit.slope);  // side by side: they nearly coincide
      dev.x.push_back(n), dev.y.push_back(fit.slope - p), dev.y_err.push_back(fit.slope_err);
      dev_deep.x.push_back(n + 0.12), dev_deep.y.push_back(deep.slope - p);
      json ratios = json::array();
      for (double zz : {100.0, 1000.0})
        if (zz < 0.8 * s.front_depth()) {
          const auto sp = s.speed_at(zz);
          ratios.push_back({{"z", zz}, {"c", num(sp.c)}, {"c0", sp.c0}, {"c_over_c0", num(sp.c / sp.c0)}});
        }
      const auto& warn = s.scene().warnings;
      table.push_back({{"dim", dim}, {"n", n}, {"a", speed_a(n)}, {"rows", s.model().rows},
                       {"measured", fit.slope}, {"err", fit.slope_err}, {"predicted", p}, {"fit_range", {fit.from, fit.to}},
                       {"measured_from_300", num(deep.slope)}, {"err_from_300", num(deep.slope_err)},
                       {"c0_slope", num(c0fit.slope)},
                       {"bottom_overlap", *std::max_element(s.model().delta0.begin(), s.model().delta0.end())},
                       {"dt", s.time_step().dt}, {"energy_drift", s.stats().energy_drift_max}, {"c_over_c0", ratios},
                       {"warnings", warn}});
    }
    a.series.push_back(pts), b.series.push_back(dev), b.series.push_back(dev_deep);
  }
  b.series.push_back(c0_dev);
  scale_to_decade(b, "measured − predicted slope");
  a.notes.push_back("a per n (weak kick v = 0.01):");
  for (double n : ns) a.notes.push_back(fmt::format("n = {}: a = {:g}", n_label(n), speed_a(n)));
  a.notes_at = plot::Panel::Corner::TopLeft;
  b.notes = {"error bars: nominal fit errors"};
  b.notes_at = plot::Panel::Corner::TopRight;
  plot::Figure f;
  f.width = 1400, f.height = 720;
  f.panels = {a, b};
  f.caption = fmt::format("weak pulses (v = {:g}) in pristine columns: 1D {} grains (fit z = {:g}–{:g}), 2D W = 8 × {} rows (fit z = {:g}–{:g})",
                          kWeakV, cfg.grains_1d, cfg.fit_from_1d, cfg.fit_to_1d, cfg.rows_2d, cfg.fit_from_2d, cfg.fit_to_2d);
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file}, {"runs", table}, {"predicted", "(n − 2)/(2(n − 1)) = [1 − 1/(n−1)]/2"}};
  return out;
}

}  // namespace gp::figures
