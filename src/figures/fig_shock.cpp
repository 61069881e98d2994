// Fig. 7: ξ(z) = (c_strong − c_weak)/c_weak for strong kicks (n = 3), the
// Levenberg–Marquardt fit of b0 + Σ b_k exp(−d_k z), the paper's Eq. (14),
// and Nesterenko's long-wave prediction from the measured pulse force.
#include "figures/figures.hpp"

#include <cmath>

#include <fmt/format.h>

#include "analysis/exponential_fit.hpp"
#include "analysis/shock.hpp"
#include "figures/catalogue.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

namespace {

// The paper's Eq. (14) (n = 3, v_impact = 1, fitted over 100 < z < 10 000).
const double kPaperB0 = 0.04107;
const double kPaperB[3] = {0.2519, 0.4527, 0.8019};
const double kPaperD[3] = {0.0003244, 0.001911, 0.01019};

double paper_xi(double z) {
  double v = kPaperB0;
  for (int k = 0; k < 3; ++k) v += kPaperB[k] * std::exp(-kPaperD[k] * z);
  return v;
}

// Nesterenko's ξ at each depth from the strong run's measured Fm/F0.
void nesterenko_curve(const RunOutcome& strong, double n, const std::vector<double>& depths, std::vector<double>& z,
                      std::vector<double>& xi, std::vector<double>& fr) {
  z.clear(), xi.clear(), fr.clear();
  for (double d : depths) {
    const int i = int(std::lround(d));
    if (i < 1 || i >= int(strong.peak_force.size()) || !(strong.static_force[i] > 0) || !(strong.peak_force[i] > 0)) continue;
    const double r = strong.peak_force[i] / strong.static_force[i];
    z.push_back(d);
    fr.push_back(r);
    xi.push_back(nesterenko_speed_ratio(r, n) - 1.0);
  }
}

double pi_scaling(double v, double a, double n, double g) { return v * v * std::pow(a, 1.0 / (n - 1)) / std::pow(g, n / (n - 1)); }

}  // namespace

FigureResult figure_shock(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig7";
  out.file = "fig7_xi_shock_1d_n3.png";
  const Simulation& weak = runs.sim(shock_run(kShockA, 0));
  const double deepest = weak.front_depth();
  const double zmax = std::min(cfg.xi_fit_to, deepest / (1.0 + weak.scene().analysis.window) - 10);
  const auto depths = log_spaced_depths(10.0, zmax, 16);

  plot::Panel panel;
  panel.logx = panel.logy = true;
  panel.xlabel = "depth z (grains below the surface)";
  panel.ylabel = "ξ(z) = (c#dstrong#u − c#dweak#u) / c#dweak#u";
  panel.title = fmt::format("Fig. 7: shock speed excess, 1D, n = 3, a = {:g} (Π = {:.2g})", kShockA,
                            pi_scaling(1.0, kShockA, kShockN, 0.01));
  json per_v = json::array();
  ExponentialSumFit fit;
  std::vector<double> fz, fxi;
  int k = 0;
  for (double v : cfg.shock_v) {
    const auto& name = shock_run(kShockA, v);
    if (!runs.ok(name)) continue;
    const Simulation& s = runs.sim(name);
    auto xi = xi_profile(s, weak, depths);
    plot::Series pts;
    pts.label = fmt::format("v#dimpact#u = {:g}", v);
    pts.style = plot::Style::Markers;
    pts.colour = v == 1.0 ? plot::Blue : plot::nth_colour(k + 2);
    pts.marker = marker(k);
    json table = json::array();
    for (const auto& p : xi) {
      pts.x.push_back(p.z), pts.y.push_back(p.xi);
      table.push_back({{"z", p.z}, {"xi", p.xi}, {"c_strong", p.c_strong}, {"c_weak", p.c_weak}});
    }
    panel.series.push_back(pts);
    // Nesterenko from this run's peak force.
    std::vector<double> nz, nxi, nfr;
    nesterenko_curve(runs.at(name), kShockN, depths, nz, nxi, nfr);
    double sum2 = 0;
    int cnt = 0;
    for (std::size_t i = 0; i < nz.size(); ++i)
      for (const auto& p : xi)
        if (std::fabs(p.z - nz[i]) < 1e-9 && p.z >= cfg.xi_fit_from) sum2 += std::pow(nxi[i] - p.xi, 2), ++cnt;
    plot::Series nes;
    nes.label = v == 1.0 ? "Nesterenko long-wave, from measured F#dm#u/F#d0#u" : "";
    nes.colour = pts.colour;
    nes.line_style = 3;
    nes.x = nz, nes.y = nxi;
    panel.series.push_back(nes);
    json nt = json::array();
    for (std::size_t i = 0; i < nz.size(); ++i) nt.push_back({{"z", nz[i]}, {"f_r", nfr[i]}, {"xi_nesterenko", nxi[i]}});
    per_v.push_back({{"v_impact", v}, {"a", kShockA}, {"Pi", pi_scaling(v, kShockA, kShockN, 0.01)}, {"xi", table},
                     {"nesterenko", nt}, {"nesterenko_rms_dev", num(cnt ? std::sqrt(sum2 / cnt) : NAN)}});
    if (v == 1.0)
      for (const auto& p : xi)
        if (p.z >= cfg.xi_fit_from && p.z <= cfg.xi_fit_to) fz.push_back(p.z), fxi.push_back(p.xi);
    ++k;
  }
  // The project's a = 1e4 at v = 1: a smaller Π, a smaller ξ.
  if (runs.ok(shock_run(kShockAProject, 1.0)) && runs.ok(shock_run(kShockAProject, 0))) {
    auto xi = xi_profile(runs.sim(shock_run(kShockAProject, 1.0)), runs.sim(shock_run(kShockAProject, 0)), depths);
    plot::Series pts;
    pts.label = fmt::format("v#dimpact#u = 1, a = {:g} (Π = {:.2g})", kShockAProject, pi_scaling(1.0, kShockAProject, kShockN, 0.01));
    pts.style = plot::Style::Markers;
    pts.colour = plot::Grey;
    pts.marker = "○";
    json table = json::array();
    for (const auto& p : xi) pts.x.push_back(p.z), pts.y.push_back(p.xi), table.push_back({{"z", p.z}, {"xi", p.xi}});
    panel.series.push_back(pts);
    per_v.push_back({{"v_impact", 1.0}, {"a", kShockAProject}, {"Pi", pi_scaling(1.0, kShockAProject, kShockN, 0.01)}, {"xi", table}});
  }
  fit = fit_exponential_sum(fz, fxi, 3);
  if (fit.ok || !fit.b.empty()) {
    plot::Series line;
    line.label = "LM fit b#d0#u + Σ b#dk#u exp(−d#dk#u z), v = 1";
    line.colour = plot::Blue;
    for (const double z : log_spaced_depths(cfg.xi_fit_from, fz.empty() ? cfg.xi_fit_to : fz.back(), 40))
      line.x.push_back(z), line.y.push_back(fit.eval(z));
    panel.series.push_back(line);
  }
  {
    plot::Series eq;
    eq.label = "paper Eq. (14)";
    eq.colour = plot::Black;
    eq.line_style = 2;
    for (const double z : log_spaced_depths(100, 10000, 40)) eq.x.push_back(z), eq.y.push_back(paper_xi(z));
    panel.series.push_back(eq);
  }
  panel.legend_at = plot::Panel::Corner::BottomLeft;
  panel.notes_at = plot::Panel::Corner::TopRight;
  panel.room_bottom = 0.55;  // legend below the data (it hid the v = 0.3 points), notes above it
  panel.room_top = 0.3;
  if (!fit.b.empty()) {
    panel.notes = {fmt::format("fit {:g}–{:g}: b#d0#u = {:.4f}±{:.4f}", cfg.xi_fit_from, fz.empty() ? 0.0 : fz.back(), fit.b0, fit.b0_err)};
    for (std::size_t i = 0; i < fit.b.size(); ++i)
      panel.notes.push_back(fmt::format("b#d{}#u = {:.4f}±{:.4f}, d#d{}#u = {:.3e}±{:.1e}", i + 1, fit.b[i], fit.b_err[i], i + 1,
                                        fit.d[i], fit.d_err[i]));
    if (fit.alpha.size() == 2)
      panel.notes.push_back(fmt::format("α = {:.2f}, {:.2f}; β = {:.2f}, {:.2f} (paper 1.8, 5.8)", fit.alpha[0], fit.alpha[1],
                                        fit.beta[0], fit.beta[1]));
  }
  plot::Figure f;
  f.panels.push_back(panel);
  f.caption = fmt::format("a = {:g} chosen so that Π = v² a^(1/(n−1)) / g^(n/(n−1)) ≈ 6e5 (physics.md); the paper does not state a",
                          kShockA);
  write_png(f, dir, out.file);

  json jfit = {{"ok", fit.ok},
               {"status", fit.status},
               {"points", fit.points},
               {"fit_range", {cfg.xi_fit_from, fz.empty() ? 0.0 : fz.back()}},
               {"b0", fit.b0},
               {"b0_err", fit.b0_err},
               {"b", fit.b},
               {"b_err", fit.b_err},
               {"d", fit.d},
               {"d_err", fit.d_err},
               {"alpha", fit.alpha},
               {"alpha_err", fit.alpha_err},
               {"beta", fit.beta},
               {"beta_err", fit.beta_err},
               {"rms_residual", fit.rms},
               {"n", kShockN},
               {"a", kShockA},
               {"v_impact", 1.0},
               {"Pi", pi_scaling(1.0, kShockA, kShockN, 0.01)},
               {"paper",
                {{"b0", kPaperB0},
                 {"b", {kPaperB[0], kPaperB[1], kPaperB[2]}},
                 {"d", {kPaperD[0], kPaperD[1], kPaperD[2]}},
                 {"alpha", {kPaperB[1] / kPaperB[0], kPaperB[2] / kPaperB[1]}},
                 {"beta", {kPaperD[1] / kPaperD[0], kPaperD[2] / kPaperD[1]}},
                 {"alpha_quoted", 1.8},
                 {"beta_quoted", 5.8},
                 {"fit_range", {100, 10000}},
                 {"a", "not stated"}}}};
  out.numbers = {{"file", out.file}, {"xi_fit", jfit}, {"runs", per_v}};
  return out;
}

}  // namespace gp::figures
