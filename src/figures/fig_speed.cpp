// Figs. 3–6: pulse speed c(z) in pristine columns, weak and strong kicks,
// with the predicted scaling c ∝ z^([1 − 1/(n−1)]/2) drawn through the weak data.
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/scaling_fits.hpp"
#include "figures/catalogue.hpp"

namespace gp::figures {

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

  plot::Panel panel;
  panel.logx = panel.logy = true;
  panel.xlabel = dim == 1 ? "depth z (grains below the surface)" : "depth z (rows below the surface)";
  panel.ylabel = dim == 1 ? "pulse speed c (grains / time)" : "pulse speed c (rows / time)";
  panel.title = fmt::format("Fig. {}: c(z), {}D{}, n = {}, a = {:g}", fig, dim, dim == 2 ? " (W = 8)" : "",
                            n == 2.5 ? "5/2" : fmt::format("{:g}", n), speed_a(n));
  panel.series.push_back(speed_points(weak, fmt::format("v#dimpact#u = {:g} (weak)", kWeakV), plot::Blue, marker(0)));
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
    panel.series.push_back(speed_points(s, fmt::format("v#dimpact#u = {:g}", v), plot::nth_colour(k), marker(k)));
    json xi = json::array();
    for (double zz : {10.0, 100.0, 1000.0})
      if (zz < 0.8 * s.front_depth()) {
        const double cs = s.speed_at(zz).c, cw = weak.speed_at(zz).c;
        xi.push_back({{"z", zz}, {"c_strong", num(cs)}, {"c_weak", num(cw)}, {"xi", num(cs / cw - 1)}});
      }
    strong.push_back({{"v_impact", v}, {"xi", xi}, {"energy_drift", s.stats().energy_drift_max},
                      {"sideways_ke_max", s.stats().sideways_ke_max}});
    ++k;
  }
  const double zlo = weak.speed_profile().empty() ? from : weak.speed_profile().front().depth;
  panel.series.push_back(power_line(A.A, p, zlo, weak.front_depth(),
                                    fmt::format("A z#u{}#d (predicted exponent)", n == 2.5 ? "1/6" : (n == 6 ? "2/5" : fmt::format("{:.3g}", p))),
                                    plot::Black));
  // Long-wave theory, no fitted parameter.
  {
    plot::Series c0;
    c0.label = dim == 1 ? "c#d0#u(z) = sqrt(k(δ(z))/m)" : "c#d0#u(z), plane wave (physics.md)";
    c0.colour = plot::Grey;
    c0.line_style = 2;
    for (int i = 0; i <= 60; ++i) {
      const double zz = zlo * std::pow(weak.front_depth() / zlo, i / 60.0);
      c0.x.push_back(zz);
      c0.y.push_back(weak.c0_at_depth(zz));
    }
    panel.series.push_back(c0);
  }
  // Enough decimals that the uncertainty shows (one significant digit of it), at least four.
  const int decimals = std::clamp(int(std::ceil(-std::log10(std::max(fit.slope_err, 1e-12)))), 4, 8);
  panel.notes = {fmt::format("weak: slope {:.{}f} ± {:.{}f} over z = {:g}–{:g}", fit.slope, decimals, fit.slope_err, decimals,
                             fit.from, fit.to),
                 fmt::format("predicted [1 − 1/(n−1)]/2 = {:.4f}", p),
                 fmt::format("prefactor A = {:.4g} (exponent held at the prediction)", A.A)};
  json ratios = json::array();
  for (double zz : {100.0, 300.0, 1000.0, 3000.0}) {
    if (zz > 0.8 * weak.front_depth()) continue;
    const auto sp = weak.speed_at(zz);
    ratios.push_back({{"z", zz}, {"c", num(sp.c)}, {"c0", sp.c0}, {"c_over_c0", num(sp.c / sp.c0)}});
  }
  panel.room_top = 0.45;  // the legend sits above the data, not on the strong-kick points
  plot::Figure f;
  f.panels.push_back(panel);
  f.caption = fmt::format("grainpulse {} run{}; markers: fastest {} tracked; c = median secant slope of the front track",
                          dim == 1 ? "1D" : "2D", cfg.quick ? " (--quick: small column)" : "", dim == 1 ? "grain" : "row");
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file},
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

}  // namespace gp::figures
