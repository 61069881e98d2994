// The 3D figure (issue 14; beyond the paper, which stops at 2D): c(z) in pristine fcc columns for
// n = 5/2 and 6 against the predicted exponents; the c0 prefactors of 1D, 2D and 3D side by side;
// and the void prefactor A/A0 against the void fraction ε in 3D, the paper's Fig. 9 one dimension up.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "figures/figures.hpp"
#include "figures/void_study.hpp"

namespace gp::figures {

namespace {

const char* const kUnits = "m = r#dc#u = 1, g = 0.01 r#dc#u/τ#u2#d; z and c in each column's own unit: grains (1D), rows (2D), layers (3D)";

double weak_exponent(double n) { return (n - 2.0) / (2.0 * (n - 1.0)); }

// A of c = A z^p over the run's fit range, the exponent held at p.
FixedExponentPrefactor held_prefactor(const Simulation& s, double from, double to, double p) {
  std::vector<double> z, c;
  profile_in_range(s, from, std::min(to, s.fit().to), z, c);
  return prefactor_at_fixed_exponent(z, c, p);
}

}  // namespace

FigureResult figure_3d(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "columns_3d";
  out.file = "columns_3d_c_vs_z_prefactors_voids.png";
  json numbers = json::object();

  // (a) c(z) in 3D, n = 5/2 and 6, with A z^p at the predicted p and c0(z).
  plot::Panel a;
  a.vx0 = 0.08, a.vx1 = 0.47, a.vy0 = 0.60, a.vy1 = 0.93;
  a.text_scale = 0.75;
  a.logx = a.logy = true;
  a.xlabel = "depth z (layers below the surface)";
  a.ylabel = "pulse speed c (layers per τ)";
  a.title = fmt::format("(a) c(z), 3D fcc, W = B = 4, {} layers", cfg.layers_3d);
  a.room_top = 2.2, a.room_bottom = 0.9;  // the legend above the data (1500 layers reach c ≈ 60), the notes below it
  json slopes = json::object();
  int k = 0;
  for (double n : {2.5, 6.0}) {
    const std::string name = speed_run(3, n, kWeakV);
    const std::string key = fmt::format("n{:g}", n);
    if (!runs.ok(name)) {
      slopes[key] = {{"error", runs.at(name).error}};
      continue;
    }
    const Simulation& s = runs.sim(name);
    const auto fit = s.fit();
    const double p = weak_exponent(n);
    const auto A = held_prefactor(s, s.scene().analysis.fit_from, s.scene().analysis.fit_to, p);
    const plot::Colour colour = k == 0 ? plot::Blue : plot::Vermilion;
    a.series.push_back(speed_points(s, fmt::format("n = {}: measured", n == 2.5 ? "5/2" : "6"), colour, marker(k)));
    const double z0 = s.speed_profile().empty() ? fit.from : s.speed_profile().front().depth;
    a.series.push_back(power_line(A.A, p, z0, s.front_depth(), fmt::format("A z#u{}#d", n == 2.5 ? "1/6" : "2/5"), plot::Black));
    plot::Series c0;
    c0.colour = plot::Grey, c0.line_style = 3, c0.line_width = 2.5;
    c0.label = k == 0 ? "c#d0#u(z), plane wave (physics.md)" : "";
    for (const auto& sp : s.speed_profile()) c0.x.push_back(sp.depth), c0.y.push_back(sp.c0);
    a.series.push_back(c0);
    a.notes.push_back(fmt::format("n = {}: slope {:.4f} ± {:.4f}, predicted {}", n == 2.5 ? "5/2" : "6", fit.slope, fit.slope_err,
                                  n == 2.5 ? "1/6" : "2/5"));
    json ratios = json::array();
    for (double zz : {100.0, 300.0, 1000.0})
      if (zz <= 0.8 * s.front_depth()) {
        const auto sp = s.speed_at(zz);
        ratios.push_back({{"z", zz}, {"c", num(sp.c)}, {"c0", sp.c0}, {"c_over_c0", num(sp.c / sp.c0)}});
      }
    slopes[key] = {{"measured", fit.slope}, {"err", fit.slope_err}, {"predicted", p}, {"a", speed_a(n)},
                   {"fit_range", {fit.from, fit.to}}, {"fit_points", fit.points}, {"layers", s.model().rows},
                   {"cross_section", {s.model().width, s.model().breadth}}, {"prefactor_fixed_exponent", {{"A", A.A}, {"err", A.A_err}}},
                   {"c_over_c0", ratios},
                   {"symmetry", {{"sideways_ke_max", s.stats().sideways_ke_max}, {"symmetry_broken_time", s.stats().symmetry_broken_time}}}};
    ++k;
  }
  a.notes_at = plot::Panel::Corner::BottomRight;
  numbers["slopes"] = slopes;

  // (b) c / z^(1/6) for 1D, 2D and 3D (n = 5/2, weak): the measured points and c0's own.
  plot::Panel b;
  b.vx0 = 0.58, b.vx1 = 0.97, b.vy0 = 0.60, b.vy1 = 0.93;
  b.text_scale = 0.75;
  b.logx = true;
  b.xlabel = "depth z (grains, rows, layers)";
  b.ylabel = "c / z#u1/6#d";
  b.title = "(b) c#d0#u prefactors by dimension, n = 5/2";
  b.legend_at = plot::Panel::Corner::BottomRight;
  b.room_bottom = 1.6;
  json prefactors = json::object();
  const double p25 = weak_exponent(2.5);
  for (int dim : {1, 2, 3}) {
    const std::string name = speed_run(dim, 2.5, kWeakV);
    const std::string key = fmt::format("{}d", dim);
    if (!runs.ok(name)) {
      prefactors[key] = {{"error", runs.at(name).error}};
      continue;
    }
    const Simulation& s = runs.sim(name);
    const plot::Colour colour = dim == 1 ? plot::Green : dim == 2 ? plot::Orange : plot::Blue;
    plot::Series pts, c0;
    pts.style = plot::Style::Markers, pts.colour = colour, pts.marker = marker(dim - 1);
    pts.label = fmt::format("{}D measured", dim);
    c0.colour = colour, c0.line_style = 3, c0.line_width = 2.5;
    c0.label = fmt::format("{}D c#d0#u", dim);
    const double from = s.scene().analysis.fit_from;
    for (const auto& sp : s.speed_profile()) {
      if (sp.depth < 0.5 * from || !std::isfinite(sp.c)) continue;
      pts.x.push_back(sp.depth), pts.y.push_back(sp.c / std::pow(sp.depth, p25));
      c0.x.push_back(sp.depth), c0.y.push_back(sp.c0 / std::pow(sp.depth, p25));
    }
    b.series.push_back(pts), b.series.push_back(c0);
    const auto A = held_prefactor(s, from, s.scene().analysis.fit_to, p25);
    // c0 is not a pure power (the depth convention's z + 1, and in 2D/3D the bond angle the
    // compaction tilts): its prefactor is quoted at one depth for every dimension, z = 300, the
    // deepest the --quick 3D column reaches (physics.md lists c0 there: 43.01, 48.03, 52.34).
    constexpr double zq = 300;
    prefactors[key] = {{"c0_over_z_p", {{"z", zq}, {"c0", s.c0_at_depth(zq)}, {"value", s.c0_at_depth(zq) / std::pow(zq, p25)}}},
                       {"measured_A", {{"A", A.A}, {"err", A.A_err}, {"fit_range", {from, std::min(s.scene().analysis.fit_to, s.fit().to)}}}},
                       {"unit", dim == 1 ? "grains per τ" : dim == 2 ? "rows per τ" : "layers per τ"}};
  }
  numbers["c0_prefactors"] = prefactors;

  // (c) A/A0 against ε in 3D, the exponent held at 1/6; A0 from the same cross-section without voids.
  plot::Panel c;
  c.vx0 = 0.08, c.vx1 = 0.97, c.vy0 = 0.13, c.vy1 = 0.46;
  c.text_scale = 0.75;
  c.xlabel = "void fraction ε (realised)";
  c.ylabel = "A / A#d0#u";
  c.title = fmt::format("(c) 3D voids, W = B = {}, {} layers: A with the exponent held at 1/6, {}", cfg.width_3d_voids,
                        cfg.layers_3d_voids, cfg.seeds_3d > 1 ? fmt::format("placements 1 … {}", cfg.seeds_3d) : "one placement");
  c.legend_at = plot::Panel::Corner::BottomLeft;
  c.room_bottom = 0.8;
  json voids = json::object();
  json per_eps = json::array(), refused = json::array();
  const double vfrom = cfg.fit_from_3d_voids, vto = cfg.fit_to_3d_voids;
  if (!runs.ok(void_3d_run(0, 1))) {
    voids["error"] = runs.at(void_3d_run(0, 1)).error;
  } else {
    const double A0 = held_prefactor(runs.sim(void_3d_run(0, 1)), vfrom, vto, p25).A;
    plot::Series pts, mean_pts;
    pts.style = mean_pts.style = plot::Style::Markers;
    pts.colour = plot::SkyBlue, pts.marker = marker(5), pts.label = "one placement";
    mean_pts.colour = plot::Blue, mean_pts.marker = marker(0), mean_pts.label = "mean ± s.e. over placements";
    // k of A/A0 = 1 − k ε, least squares through (0, 1) over every placement: k = Σ ε(1 − r) / Σ ε².
    double sxy = 0, sxx = 0;
    std::vector<std::pair<double, double>> all;
    for (double e : cfg.void_fractions_3d) {
      std::vector<double> ratio, eps, k_each;
      for (int seed = 1; seed <= cfg.seeds_3d; ++seed) {
        const std::string name = void_3d_run(e, seed);
        if (!runs.ok(name)) {
          refused.push_back({{"eps", e}, {"seed", seed}, {"error", runs.at(name).error}});
          continue;
        }
        const Simulation& s = runs.sim(name);
        const double r = held_prefactor(s, vfrom, vto, p25).A / A0;
        const double ee = s.defects().void_fraction;
        ratio.push_back(r), eps.push_back(ee), k_each.push_back((1 - r) / ee);
        pts.x.push_back(ee), pts.y.push_back(r);
        sxy += ee * (1 - r), sxx += ee * ee;
        all.emplace_back(ee, r);
      }
      const MeanSe r = mean_se(ratio), ee = mean_se(eps), kk = mean_se(k_each);
      if (r.n > 0) {
        mean_pts.x.push_back(ee.mean), mean_pts.y.push_back(r.mean);
        mean_pts.y_err.push_back(std::isfinite(r.se) ? r.se : 0.0);
      }
      per_eps.push_back({{"eps_nominal", e}, {"eps_mean", num(ee.mean)}, {"A_over_A0", num(r.mean)}, {"A_over_A0_se", num(r.se)},
                         {"k", num(kk.mean)}, {"k_se", num(kk.se)}, {"placements", r.n}});
    }
    const double k_fit = sxx > 0 ? sxy / sxx : NAN;
    double rss = 0;
    for (auto [ee, r] : all) rss += std::pow(1 - r - k_fit * ee, 2);
    const double k_err = all.size() > 1 ? std::sqrt(rss / double(all.size() - 1) / sxx) : NAN;
    double emax = 0;
    for (auto [ee, r] : all) emax = std::max(emax, ee);
    auto line = [&](double kk, int style, plot::Colour col, const std::string& label) {
      plot::Series l;
      l.colour = col, l.line_style = style, l.label = label;
      l.x = {0.0, 1.1 * emax}, l.y = {1.0, 1.0 - kk * 1.1 * emax};
      c.series.push_back(l);
    };
    if (std::isfinite(k_fit)) line(k_fit, 1, plot::Black, fmt::format("1 − k ε, k = {:.3f} ± {:.3f} (3D, fitted)", k_fit, k_err));
    line(1.0, 2, plot::Grey, "1 − ε (the paper's 2D claim)");
    line(1.2, 3, plot::Purple, "1 − 1.2 ε (2D, physics.md)");
    c.series.push_back(pts), c.series.push_back(mean_pts);
    c.xmin = 0, c.xmax = 1.15 * std::max(emax, 1e-3);
    voids = {{"k", num(k_fit)}, {"k_err", num(k_err)}, {"A0", A0}, {"fit_range", {vfrom, vto}},
             {"column", {{"width", cfg.width_3d_voids}, {"breadth", cfg.width_3d_voids}, {"layers", cfg.layers_3d_voids}}},
             {"protocol", "exponent held at 1/6: ln A = mean(ln c) − mean(ln z)/6 over the fit range; A0 from the same column "
                          "without voids; k from A/A0 = 1 − k ε by least squares over every placement"},
             {"per_eps", per_eps}, {"refused", refused}};
  }
  numbers["void_prefactor"] = voids;

  plot::Figure f;
  f.width = 1500, f.height = 1200;
  f.panels = {a, b, c};
  f.caption = fmt::format("3D columns (beyond the paper){}: fcc, periodic in x and y, n = 5/2 a = 1e4 and n = 6 a = 1e8, v#dimpact#u = 0.01\n{}",
                          cfg.quick ? " --quick: short columns" : "", kUnits);
  write_png(f, dir, out.file);
  numbers["file"] = out.file;
  out.numbers = numbers;
  return out;
}

}  // namespace gp::figures
