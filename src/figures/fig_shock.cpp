// Figs. 7, 7b–e: ξ(z) = (c_strong − c_weak)/c_weak for strong kicks.
//   fig7  — the paper's case (1D, n = 3, v = 1) at the calibrated a = 3.6e5: measured ξ, the
//           Levenberg–Marquardt fit of b0 + Σ b_k exp(−d_k z), the paper's Eq. (14), Nesterenko's
//           long-wave ξ from the measured pulse force; below, the residuals against the fit and
//           ξ(a = 1e4)/ξ(a = 3.6e5), the sensitivity to the a the paper does not state.
//   fig7b — 1D, n = 5/2, 3, 6, 10 and v = 0.1, 0.3, 1: ξ with the exponential-sum and power-law fits.
//   fig7c — the same in 2D (W = 8, whole top row kicked, distances in rows).
//   fig7d — the local slope d ln ξ / d ln z of every curve: a power law would be a flat line.
//   fig7e — α = b(k+1)/b(k) and β = d(k+1)/d(k) of every fit with their errors.
#include "figures/figures.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "analysis/exponential_fit.hpp"
#include "analysis/shock.hpp"
#include "figures/catalogue.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

namespace {

constexpr double kG = 0.01;

// The paper's Eq. (14) (n = 3, v_impact = 1, fitted over 100 < z < 10 000).
const double kPaperB0 = 0.04107;
const double kPaperB[3] = {0.2519, 0.4527, 0.8019};
const double kPaperD[3] = {0.0003244, 0.001911, 0.01019};

double paper_xi(double z) {
  double v = kPaperB0;
  for (int k = 0; k < 3; ++k) v += kPaperB[k] * std::exp(-kPaperD[k] * z);
  return v;
}

// The shallowest depth with a local speed: c(z) needs the front track over z ± 3 grains (rows).
constexpr double kShallowest = 3.0;
// Local slopes from the points within ±0.25 decade (9 points at 16 per decade): the slope of a
// single neighbouring pair scatters by ~0.1 at depth, where ξ ~ 1e-2 carries the ~1e-4 noise of c.
constexpr double kSlopeHalfDecades = 0.25;

plot::Colour v_colour(double v) { return v >= 1.0 ? plot::Blue : v >= 0.3 ? plot::Orange : plot::Green; }
plot::Colour n_colour(double n) { return n == 2.5 ? plot::Vermilion : n == 3 ? plot::Blue : n == 6 ? plot::Green : plot::Purple; }
std::string v_marker(double v) { return v >= 1.0 ? "▲" : v >= 0.3 ? "■" : "●"; }
int v_line(double v) { return v >= 1.0 ? 1 : v >= 0.3 ? 3 : 2; }

std::string law_label(double n) { return n == 2.5 ? "5/2" : fmt::format("{:g}", n); }

// One strong run against its weak reference.
struct Curve {
  int dim = 1;
  double n = 3, a = 0, v = 0;
  std::vector<XiPoint> xi;
  std::vector<double> slope;      // local d ln ξ / d ln z at each point of xi
  std::vector<double> c0_ratio;   // c_strong / c0 at each point (c0 the v → 0 long-wave speed)
  XiShape shape;                  // over the figure's fit range: 3 exponentials in 1D, 2 in 2D (see kTerms)
  XiShape shape_short;            // 1D only: 2 exponentials over the 2D fit range, to compare like with like
  double fit_from = 0, fit_to = 0, short_to = 0;
  // 1D: Nesterenko's ξ from the measured F_m/F0 at each depth of xi that has both.
  std::vector<double> nz, nxi, nfr;
  double nesterenko_rms = NAN;
  double pi() const { return shock_pi(v, a, n, kG); }
  double phi() const { return shock_phi(v, a, n, kG); }
};

// Terms of the exponential sum: the paper's three over 1D's two decades (100–10 000); two over
// 2D's 1.2 decades (100–1500), where a third term is not resolved (measured: with three, one
// term runs to its bound, d → 3/z_min, b → 0, in 10 of the 12 (n, v) of the full set).
int terms_for(int dim) { return dim == 1 ? 3 : 2; }

Curve measure(const RunSet& runs, int dim, double n, double a, double v, const std::vector<double>& depths, double fit_from,
              double fit_to, double short_to) {
  Curve c;
  c.dim = dim, c.n = n, c.a = a, c.v = v, c.fit_from = fit_from, c.fit_to = fit_to, c.short_to = short_to;
  const auto& name = shock_run(dim, n, a, v);
  const Simulation& s = runs.sim(name);
  const Simulation& w = runs.sim(shock_run(dim, n, a, 0));
  c.xi = xi_profile(s, w, depths);
  std::vector<double> z, y;
  for (const auto& p : c.xi) z.push_back(p.z), y.push_back(p.xi), c.c0_ratio.push_back(p.c_strong / s.c0_at_depth(p.z));
  c.slope = local_log_slope(z, y, kSlopeHalfDecades);
  c.shape = analyse_xi_shape(z, y, fit_from, fit_to, terms_for(dim));
  if (dim == 1 && short_to > fit_from) c.shape_short = analyse_xi_shape(z, y, fit_from, short_to, 2);
  if (dim == 1) {
    const RunOutcome& r = runs.at(name);
    double sum2 = 0;
    int cnt = 0;
    for (const auto& p : c.xi) {
      const int i = int(std::lround(p.z));
      if (i < 1 || i >= int(r.peak_force.size()) || !(r.static_force[i] > 0) || !(r.peak_force[i] > 0)) continue;
      const double fr = r.peak_force[i] / r.static_force[i], xn = nesterenko_speed_ratio(fr, n) - 1.0;
      c.nz.push_back(p.z), c.nfr.push_back(fr), c.nxi.push_back(xn);
      if (p.z >= fit_from) sum2 += (xn - p.xi) * (xn - p.xi), ++cnt;
    }
    if (cnt) c.nesterenko_rms = std::sqrt(sum2 / cnt);
  }
  return c;
}

json fit_json(const ExponentialSumFit& f) {
  return {{"ok", f.ok},       {"status", f.status},       {"points", f.points},   {"b0", num(f.b0)},
          {"b0_err", num(f.b0_err)}, {"b", f.b},          {"b_err", f.b_err},     {"d", f.d},
          {"d_err", f.d_err}, {"alpha", f.alpha},         {"alpha_err", f.alpha_err}, {"beta", f.beta},
          {"beta_err", f.beta_err}, {"rms_residual", num(f.rms)}};
}

json curve_json(const Curve& c) {
  json pts = json::array();
  for (std::size_t i = 0; i < c.xi.size(); ++i)
    pts.push_back({{"z", c.xi[i].z}, {"xi", c.xi[i].xi}, {"c_strong", c.xi[i].c_strong}, {"c_weak", c.xi[i].c_weak},
                   {"c_strong_over_c0", c.c0_ratio[i]}, {"local_slope", num(c.slope[i])}});
  double smin = INFINITY, smax = -INFINITY;
  for (std::size_t i = 0; i < c.xi.size(); ++i)
    if (std::isfinite(c.slope[i]) && c.xi[i].z >= c.fit_from && c.xi[i].z <= c.fit_to)
      smin = std::min(smin, c.slope[i]), smax = std::max(smax, c.slope[i]);
  const auto& pl = c.shape.power_law;
  auto slope_near = [&](double z0) {  // the local slope at the point nearest z0 (in ln z)
    double best = NAN, dist = INFINITY;
    for (std::size_t i = 0; i < c.xi.size(); ++i)
      if (std::isfinite(c.slope[i]) && std::fabs(std::log(c.xi[i].z / z0)) < dist) dist = std::fabs(std::log(c.xi[i].z / z0)), best = c.slope[i];
    return best;
  };
  json j = {{"dimension", c.dim},
            {"n", c.n},
            {"a", c.a},
            {"v_impact", c.v},
            {"v_weak", kWeakV},
            {"Pi", c.pi()},
            {"Phi", c.phi()},
            {"xi", pts},
            {"fit_range", {c.fit_from, c.fit_to}},
            {"exp_sum", fit_json(c.shape.exp_sum)},
            {"power_law", {{"exponent", pl.slope}, {"exponent_err", pl.slope_err}, {"prefactor", std::exp(pl.intercept)}, {"points", pl.points}}},
            {"rms_ln_residual", {{"exp_sum", num(c.shape.exp_rms_ln)}, {"power_law", num(c.shape.power_rms_ln)}}},
            {"power_over_exp_rms", num(c.shape.power_rms_ln / c.shape.exp_rms_ln)},
            {"local_slope_range", {num(smin), num(smax)}},
            {"local_slope_at_fit_ends", {num(slope_near(c.fit_from)), num(slope_near(c.fit_to))}},
            {"log_curvature", {{"c2", num(c.shape.log_curvature)}, {"c2_err", num(c.shape.log_curvature_err)},
                               {"definition", "ln ξ = c0 + c1 ln z + c2 (ln z)² over the fit range; 0 for a power law"}}},
            {"shallow", {{"z", c.xi.empty() ? NAN : c.xi.front().z},
                         {"xi", c.xi.empty() ? NAN : c.xi.front().xi},
                         {"xi_limit_z_to_0", shallow_xi_limit(c.v, kWeakV, c.n)},
                         {"c_strong_over_c0", c.c0_ratio.empty() ? NAN : c.c0_ratio.front()},
                         {"c0_exponent", (c.n - 2) / (2 * (c.n - 1))}}}};
  if (c.dim == 1 && c.short_to > 0) {
    j["exp_sum_2d_range"] = fit_json(c.shape_short.exp_sum);
    j["exp_sum_2d_range"]["fit_range"] = {c.fit_from, c.short_to};
  }
  if (c.dim == 1) {
    json nt = json::array();
    for (std::size_t i = 0; i < c.nz.size(); ++i) nt.push_back({{"z", c.nz[i]}, {"f_r", c.nfr[i]}, {"xi_nesterenko", c.nxi[i]}});
    j["nesterenko"] = nt;
    j["nesterenko_rms_dev"] = num(c.nesterenko_rms);
  }
  return j;
}

// Depths with a ξ for dim: 16 per decade from the shallowest measurable to where both runs' fronts
// have covered z(1 + window) — capped at the fit range's end.
std::vector<double> xi_depths(const RunSet& runs, int dim, double n, double a, double cap) {
  const Simulation& weak = runs.sim(shock_run(dim, n, a, 0));
  const double deepest = weak.front_depth() / (1.0 + weak.scene().analysis.window) - 10;
  return log_spaced_depths(kShallowest, std::min(cap, deepest), 16);
}

plot::Series markers(const Curve& c, const std::string& label, plot::Colour colour, const std::string& glyph) {
  plot::Series s;
  s.label = label, s.style = plot::Style::Markers, s.colour = colour, s.marker = glyph;
  for (const auto& p : c.xi)
    if (p.xi > 0) s.x.push_back(p.z), s.y.push_back(p.xi);
  return s;
}

plot::Series exp_sum_line(const Curve& c, plot::Colour colour, const std::string& label, double width = 2.5) {
  plot::Series s;
  s.label = label, s.colour = colour, s.line_width = width;
  if (c.shape.exp_sum.b.empty()) return s;
  for (double z : log_spaced_depths(c.fit_from, c.fit_to, 40)) s.x.push_back(z), s.y.push_back(c.shape.exp_sum.eval(z));
  return s;
}

plot::Series power_line_of(const Curve& c, plot::Colour colour, const std::string& label) {
  plot::Series s;
  s.label = label, s.colour = colour, s.line_style = 2, s.line_width = 1.8;
  const auto& pl = c.shape.power_law;
  for (double z : log_spaced_depths(c.fit_from, c.fit_to, 10)) s.x.push_back(z), s.y.push_back(std::exp(pl.intercept + pl.slope * std::log(z)));
  return s;
}

// Fig. 7 proper: the paper's case.
void draw_paper_case(const std::vector<Curve>& n3, const Curve* project, const std::filesystem::path& dir,
                     const std::string& file, json& out) {
  const Curve* v1 = nullptr;
  for (const auto& c : n3)
    if (c.v == 1.0) v1 = &c;
  plot::Panel main, res, sens;
  main.vx0 = 0.09, main.vx1 = 0.97, main.vy0 = 0.53, main.vy1 = 0.95;
  res.vx0 = 0.10, res.vx1 = 0.50, res.vy0 = 0.26, res.vy1 = 0.42;
  sens.vx0 = 0.60, sens.vx1 = 0.97, sens.vy0 = 0.26, sens.vy1 = 0.42;
  main.logx = main.logy = res.logx = sens.logx = true;
  main.xlabel = "depth z (grains below the surface)";
  main.ylabel = "ξ(z) = (c#dstrong#u − c#dweak#u) / c#dweak#u";
  main.title = fmt::format("Fig. 7: 1D, n = 3, a = {:g} (calibrated to Eq. 14), c#dweak#u from v = {:g}", kShockA, kWeakV);
  for (const auto& c : n3) {
    main.series.push_back(markers(c, fmt::format("v = {:g} (Π = {:.2g})", c.v, c.pi()), v_colour(c.v), v_marker(c.v)));
    plot::Series nes;
    nes.label = c.v == 1.0 ? "Nesterenko ξ from measured F#dm#u/F#d0#u" : "";
    nes.colour = v_colour(c.v), nes.line_style = 3, nes.line_width = 1.5;
    nes.x = c.nz, nes.y = c.nxi;
    main.series.push_back(nes);
  }
  if (project) main.series.push_back(markers(*project, fmt::format("v = 1, a = {:g} (Π = {:.2g})", kShockAProject, project->pi()), plot::Grey, "○"));
  if (v1) main.series.push_back(exp_sum_line(*v1, plot::Vermilion, "LM fit to v = 1 (3 exponentials)"));
  plot::Series eq;
  eq.label = "paper Eq. (14)", eq.colour = plot::Black, eq.line_style = 2, eq.line_width = 1.5;
  // Eq. (14) over its own range (100–10 000) where the data reach.
  const double eq_to = std::min(10000.0, v1 && !v1->xi.empty() ? v1->xi.back().z : 10000.0);
  for (const double z : log_spaced_depths(100, eq_to, 40)) eq.x.push_back(z), eq.y.push_back(paper_xi(z));
  main.series.push_back(eq);
  main.legend_at = plot::Panel::Corner::BottomLeft;
  main.text_scale = 0.75;
  std::string fit_line = "No fit of v = 1.";
  if (v1 && !v1->shape.exp_sum.b.empty()) {
    const auto& f = v1->shape.exp_sum;
    fit_line = fmt::format("LM fit to v = 1 over z = {:g}–{:g}: b0 = {:.4f}±{:.4f}", v1->fit_from, v1->fit_to, f.b0, f.b0_err);
    for (std::size_t i = 0; i < f.b.size(); ++i)
      fmt::format_to(std::back_inserter(fit_line), "{}b{} = {:.3f}±{:.3f}, d{} = {:.3e}±{:.1e}", i == 0 || i == 2 ? ";\n" : "; ", i + 1, f.b[i],
                     f.b_err[i], i + 1, f.d[i], f.d_err[i]);
    if (f.alpha.size() == 2)
      fmt::format_to(std::back_inserter(fit_line), "; α = b(k+1)/b(k) = {:.2f}±{:.2f}, {:.2f}±{:.2f};\nβ = d(k+1)/d(k) = {:.2f}±{:.2f}, {:.2f}±{:.2f} "
                     "(paper: α ≈ 1.8, β ≈ 5.8; Eq. 14's own: α = 1.80, 1.77, β = 5.89, 5.33).",
                     f.alpha[0], f.alpha_err[0], f.alpha[1], f.alpha_err[1], f.beta[0], f.beta_err[0], f.beta[1], f.beta_err[1]);
  }
  // Residuals: the measured points and Eq. (14) against the fit, relative.
  res.xlabel = "z (grains)";
  res.ylabel = "ξ / ξ#dfit#u − 1  (%)";
  res.title = "(b) v = 1 against its LM fit: ▲ ξ, dashes Eq. (14)";
  res.text_scale = sens.text_scale = 0.7;
  json residuals = json::array();
  if (v1 && !v1->shape.exp_sum.b.empty()) {
    plot::Series pts, eqr, zero;
    pts.style = plot::Style::Markers, pts.colour = plot::Blue, pts.marker = "▲";
    for (const auto& p : v1->xi)
      if (p.z >= v1->fit_from && p.z <= v1->fit_to) {
        const double fit = v1->shape.exp_sum.eval(p.z);
        pts.x.push_back(p.z), pts.y.push_back(100 * (p.xi / fit - 1));
        residuals.push_back({{"z", p.z}, {"measured_over_fit_minus_1", p.xi / fit - 1}, {"eq14_over_fit_minus_1", paper_xi(p.z) / fit - 1}});
      }
    eqr.colour = plot::Black, eqr.line_style = 2;
    for (const double z : log_spaced_depths(std::max(100.0, v1->fit_from), v1->fit_to, 40)) eqr.x.push_back(z), eqr.y.push_back(100 * (paper_xi(z) / v1->shape.exp_sum.eval(z) - 1));
    zero.colour = plot::Grey, zero.x = {v1->fit_from, v1->fit_to}, zero.y = {0, 0}, zero.line_width = 1;
    res.series = {zero, eqr, pts};
  }
  // a-sensitivity: ξ(a = 1e4) / ξ(a = 3.6e5) at v = 1, depth by depth.
  sens.xlabel = "z (grains)";
  sens.ylabel = "ξ(a = 1e4) / ξ(a = 3.6e5)";
  sens.title = "(c) v = 1: ξ at a = 1e4 over ξ at a = 3.6e5";
  json ratio = json::array();
  if (v1 && project) {
    plot::Series r;
    r.style = plot::Style::Markers, r.colour = plot::Grey, r.marker = "○";
    for (const auto& p : project->xi)
      for (const auto& q : v1->xi)
        if (std::fabs(p.z - q.z) < 1e-9 && q.xi > 0) {
          r.x.push_back(p.z), r.y.push_back(p.xi / q.xi);
          ratio.push_back({{"z", p.z}, {"xi_a1e4", p.xi}, {"xi_a3.6e5", q.xi}, {"ratio", p.xi / q.xi}});
        }
    sens.series = {r};
  }
  plot::Figure f;
  f.width = 1300, f.height = 1400;
  f.panels = {main, res, sens};
  f.caption = fmt::format(
      "a = {:g} is calibrated, not a check: Π = v² a^(1/(n−1)) / g^(n/(n−1)) ≈ 6e5 at v = 1 reproduces Eq. (14);\n"
      "the paper does not state a. {}\nDepths in grains below the surface; c in grains per unit time (m = r_c = 1, g = 0.01),\n"
      "measured over z(1 ± 0.2), or over ±3 grains where that is more.",
      kShockA, fit_line);
  write_png(f, dir, file);
  out["residuals_v1"] = residuals;
  out["a_sensitivity"] = {{"a", {kShockAProject, kShockA}}, {"v_impact", 1.0}, {"by_depth", ratio}};
}

// Figs. 7b / 7c: one panel per law n, the kicks v in each.
void draw_grid(int dim, const std::vector<Curve>& curves, const std::vector<double>& ns, const std::filesystem::path& dir,
               const std::string& file) {
  plot::Figure f;
  f.width = 1500, f.height = 1200;
  const char* unit = dim == 1 ? "grains" : "rows";
  for (std::size_t k = 0; k < ns.size(); ++k) {
    plot::Panel p;
    const int col = int(k % 2), row = int(k / 2);
    p.vx0 = col ? 0.57 : 0.08, p.vx1 = col ? 0.97 : 0.48;
    p.vy0 = row ? 0.19 : 0.61, p.vy1 = row ? 0.49 : 0.93;
    p.logx = p.logy = true;
    p.text_scale = 0.7;
    p.xlabel = fmt::format("depth z ({} below the surface)", unit);
    p.ylabel = "ξ(z)";
    p.title = fmt::format("({}) n = {}, a = {:.3g}", char('a' + k), law_label(ns[k]), shock_a(ns[k]));
    for (const auto& c : curves) {
      if (c.n != ns[k]) continue;
      p.series.push_back(markers(c, fmt::format("v = {:g}: Π = {:.2g}, Φ = {:.2g}", c.v, c.pi(), c.phi()), v_colour(c.v), v_marker(c.v)));
      // The fits in colours of their own over the markers: black the exponential sum, vermilion the power law.
      p.series.push_back(exp_sum_line(c, plot::Black, c.v == 1.0 ? fmt::format("exponential sum ({} terms), each v", terms_for(dim)) : "", 1.3));
      p.series.push_back(power_line_of(c, plot::Vermilion, c.v == 1.0 ? "power law A z#u−p#d, each v" : ""));
    }
    p.legend_at = plot::Panel::Corner::TopRight;
    p.room_top = 0.7;  // the legend above the data
    f.panels.push_back(p);
  }
  f.caption = fmt::format(
      "Fig. 7{}: ξ(z), {}, c#dweak#u from v = {:g}; fits over z = {:g}–{:g} {}:\n"
      "black the exponential sum (Eq. 14's form), vermilion a power law. a^(1/n) is the same for every n, so\n"
      "Φ = a^(1/n) v^(2(n−1)/n) / g, the depth where the static load reaches the kick's force scale, is the same at each v.\n"
      "Depths in {}; c in {} per unit time (m = r_c = 1, g = 0.01). α, β with their errors: Fig. 7e, figures.json.",
      dim == 1 ? "b" : "c", dim == 1 ? "1D chain" : "2D, W = 8, whole top row kicked", kWeakV, curves.empty() ? 0.0 : curves.front().fit_from,
      curves.empty() ? 0.0 : curves.front().fit_to, unit, unit, unit);
  write_png(f, dir, file);
}

// Fig. 7d: local slopes.
void draw_slopes(const std::vector<Curve>& one, const std::vector<Curve>& two, const std::filesystem::path& dir, const std::string& file) {
  plot::Figure f;
  f.width = 1500, f.height = 760;
  for (int dim : {1, 2}) {
    plot::Panel p;
    p.vx0 = dim == 1 ? 0.07 : 0.56, p.vx1 = dim == 1 ? 0.47 : 0.96, p.vy0 = 0.24, p.vy1 = 0.92;
    p.logx = true;
    p.text_scale = 0.8;
    p.xlabel = fmt::format("depth z ({})", dim == 1 ? "grains" : "rows");
    p.ylabel = "d ln ξ / d ln z";
    p.title = fmt::format("({}) {}: local slope of ξ (a power law is a flat line)", dim == 1 ? 'a' : 'b', dim == 1 ? "1D" : "2D, W = 8");
    for (const auto& c : dim == 1 ? one : two) {
      plot::Series s;
      s.label = c.v == 1.0 ? fmt::format("n = {}", law_label(c.n)) : "";
      s.colour = n_colour(c.n), s.line_style = v_line(c.v), s.line_width = 1.8;
      for (std::size_t i = 0; i < c.xi.size(); ++i)
        if (std::isfinite(c.slope[i])) s.x.push_back(c.xi[i].z), s.y.push_back(c.slope[i]);
      p.series.push_back(s);
    }
    p.legend_at = plot::Panel::Corner::BottomLeft;
    f.panels.push_back(p);
  }
  f.caption = "Fig. 7d: d ln ξ / d ln z from the points within ±0.25 decade; solid v = 1, long dashes v = 0.3, short dashes v = 0.1.\n"
              "Shallow: ξ tends to the finite (v / v#dweak#u)#u(n−2)/n#d − 1 where both kicks are solitary waves, z ≪ Φ(v#dweak#u) = 28, 15,\n"
              "3.3, 1.8 grains for n = 5/2, 3, 6, 10: the slope rises toward 0 for n = 5/2 and 3; for n = 6 and 10 z = 3 is not shallow enough.";
  write_png(f, dir, file);
}

// Fig. 7e: α = b(k+1)/b(k) and β = d(k+1)/d(k) of every fit, with their errors, against n.
void draw_alpha_beta(const std::vector<Curve>& one, const std::vector<Curve>& two, const std::filesystem::path& dir, const std::string& file) {
  plot::Figure f;
  f.width = 1500, f.height = 800;
  for (int which : {0, 1}) {  // α, β
    plot::Panel p;
    p.vx0 = which ? 0.56 : 0.07, p.vx1 = which ? 0.97 : 0.48, p.vy0 = 0.2, p.vy1 = 0.9;
    p.text_scale = 0.8;
    p.xlabel = "law: 1 = n 5/2, 2 = n 3, 3 = n 6, 4 = n 10";
    p.ylabel = which ? "β = d#dk+1#u / d#dk#u" : "α = b#dk+1#u / b#dk#u";
    p.title = which ? "(b) β" : "(a) α";
    p.xmin = 0.5, p.xmax = 4.5;
    p.ymin = 0, p.ymax = which ? 12 : 5;
    // At each law's position: 1D k = 1, 1D k = 2, 2D side by side, and the three v's a little apart within each.
    auto add = [&](const Curve& c, std::size_t k, const std::string& glyph, double offset) {
      const auto& fit = c.shape.exp_sum;
      const auto& val = which ? fit.beta : fit.alpha;
      const auto& err = which ? fit.beta_err : fit.alpha_err;
      if (k >= val.size() || !std::isfinite(val[k])) return;
      const double position = c.n == 2.5 ? 1 : c.n == 3 ? 2 : c.n == 6 ? 3 : 4;
      const double x = position + offset + (c.v >= 1.0 ? 0.06 : c.v >= 0.3 ? 0.0 : -0.06);
      plot::Series m, bar;
      m.style = plot::Style::Markers, m.colour = v_colour(c.v), m.marker = glyph;
      m.x = {x}, m.y = {val[k]};
      bar.colour = v_colour(c.v), bar.line_width = 1.2;
      bar.x = {x, x}, bar.y = {std::max(0.0, val[k] - err[k]), val[k] + err[k]};
      p.series.push_back(bar), p.series.push_back(m);
    };
    for (const auto& c : one) add(c, 0, "●", -0.25), add(c, 1, "▲", -0.03);
    for (const auto& c : two) add(c, 0, "○", 0.22);
    plot::Series unity, paper;
    unity.colour = plot::Grey, unity.line_style = 2, unity.x = {0.5, 4.5}, unity.y = {1, 1};
    paper.label = "paper, n = 3, v = 1", paper.style = plot::Style::Markers, paper.colour = plot::Black, paper.marker = "◆";
    paper.x = {2.0 - 0.03}, paper.y = {which ? 5.8 : 1.8};
    p.series.push_back(unity), p.series.push_back(paper);
    for (double v : {0.1, 0.3, 1.0}) {
      plot::Series key;
      key.label = fmt::format("v = {:g}", v), key.style = plot::Style::Markers, key.colour = v_colour(v), key.marker = "■";
      p.series.push_back(key);
    }
    p.legend_at = which ? plot::Panel::Corner::TopLeft : plot::Panel::Corner::TopRight;
    f.panels.push_back(p);
  }
  f.caption = "Fig. 7e: the ratios of the exponential-sum fits (Fig. 7b, 7c), ± one standard error (first-order, with the fits' full covariance).\n"
              "● k = 1, ▲ k = 2: 1D, 3 exponentials; ○: 2D (W = 8), 2 exponentials. Grey dashes: 1 (the paper: α, β > 1 in all cases studied).";
  write_png(f, dir, file);
}

}  // namespace

FigureResult figure_shock(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig7";
  out.file = "fig7_xi_shock_1d_n3.png";
  const std::string grid1 = "fig7b_xi_1d_n_v.png", grid2 = "fig7c_xi_2d_n_v.png", slopes = "fig7d_xi_local_slope.png",
                    ratios = "fig7e_alpha_beta.png";

  std::vector<Curve> one, two;
  for (int dim : {1, 2})
    for (double n : cfg.shock_n) {
      const double a = shock_a(n);
      if (!runs.ok(shock_run(dim, n, a, 0))) continue;
      const double cap = dim == 1 ? cfg.xi_fit_to : cfg.xi_fit_to_2d;
      const auto depths = xi_depths(runs, dim, n, a, cap);
      for (double v : cfg.shock_v) {
        if (!runs.ok(shock_run(dim, n, a, v))) continue;
        (dim == 1 ? one : two).push_back(measure(runs, dim, n, a, v, depths, cfg.xi_fit_from, depths.empty() ? cap : depths.back(),
                                                 dim == 1 ? cfg.xi_fit_to_2d : 0.0));
      }
    }
  std::vector<Curve> n3;
  for (const auto& c : one)
    if (c.n == kShockN) n3.push_back(c);
  std::unique_ptr<Curve> project;
  if (runs.ok(shock_run(1, kShockN, kShockAProject, 1.0)) && runs.ok(shock_run(1, kShockN, kShockAProject, 0)) && !n3.empty()) {
    std::vector<double> depths;
    for (const auto& p : n3.front().xi) depths.push_back(p.z);
    project = std::make_unique<Curve>(measure(runs, 1, kShockN, kShockAProject, 1.0, depths, n3.front().fit_from, n3.front().fit_to, 0.0));
  }
  json paper_case;
  draw_paper_case(n3, project.get(), dir, out.file, paper_case);
  draw_grid(1, one, cfg.shock_n, dir, grid1);
  draw_grid(2, two, cfg.shock_n, dir, grid2);
  draw_slopes(one, two, dir, slopes);
  draw_alpha_beta(one, two, dir, ratios);

  // The headline fit: n = 3, v = 1, a = 3.6e5, beside Eq. (14).
  json jfit = nullptr;
  for (const auto& c : n3)
    if (c.v == 1.0) {
      jfit = fit_json(c.shape.exp_sum);
      jfit["fit_range"] = {c.fit_from, c.fit_to};
      jfit["n"] = c.n, jfit["a"] = c.a, jfit["v_impact"] = c.v, jfit["Pi"] = c.pi();
      jfit["a_is"] = "calibrated: chosen so that ξ reproduces Eq. (14); the paper does not state a";
    }
  if (jfit.is_object())
    jfit["paper"] = {{"b0", kPaperB0},
                     {"b", {kPaperB[0], kPaperB[1], kPaperB[2]}},
                     {"d", {kPaperD[0], kPaperD[1], kPaperD[2]}},
                     {"alpha", {kPaperB[1] / kPaperB[0], kPaperB[2] / kPaperB[1]}},
                     {"beta", {kPaperD[1] / kPaperD[0], kPaperD[2] / kPaperD[1]}},
                     {"alpha_quoted", 1.8},
                     {"beta_quoted", 5.8},
                     {"fit_range", {100, 10000}},
                     {"a", "not stated"}};
  json per_v = json::array(), grid = {{"1d", json::array()}, {"2d", json::array()}};
  for (const auto& c : n3) per_v.push_back(curve_json(c));
  if (project) per_v.push_back(curve_json(*project));
  // The (dim, n, v) table: α, β, and whether ξ is a power law.
  json table = json::array();
  for (const auto* set : {&one, &two})
    for (const auto& c : *set) {
      const json cj = curve_json(c);
      grid[c.dim == 1 ? "1d" : "2d"].push_back(cj);
      const auto& f = c.shape.exp_sum;
      table.push_back({{"dimension", c.dim}, {"n", c.n}, {"v_impact", c.v}, {"a", c.a}, {"Pi", c.pi()}, {"Phi", c.phi()},
                       {"fit_range", {c.fit_from, c.fit_to}}, {"terms", int(f.b.size())}, {"fit_ok", f.ok}, {"alpha", f.alpha}, {"alpha_err", f.alpha_err},
                       {"beta", f.beta}, {"beta_err", f.beta_err},
                       {"rms_ln_exp_sum", num(c.shape.exp_rms_ln)}, {"rms_ln_power_law", num(c.shape.power_rms_ln)},
                       {"power_law_exponent", c.shape.power_law.slope},
                       {"local_slope_at_fit_ends", cj["local_slope_at_fit_ends"]},
                       {"log_curvature", c.shape.log_curvature}, {"log_curvature_err", c.shape.log_curvature_err},
                       {"xi_shallowest", {{"z", c.xi.empty() ? NAN : c.xi.front().z}, {"xi", c.xi.empty() ? NAN : c.xi.front().xi}}},
                       {"xi_limit_z_to_0", shallow_xi_limit(c.v, kWeakV, c.n)}});
    }
  out.numbers = {{"file", out.file},
                 {"files", {out.file, grid1, grid2, slopes, ratios}},
                 {"xi_fit", jfit},
                 {"runs", per_v},
                 {"residuals_v1", paper_case["residuals_v1"]},
                 {"a_sensitivity", paper_case["a_sensitivity"]},
                 {"grid", grid},
                 {"table", table},
                 {"a_rule", fmt::format("a = {:g}^(n/3): a^(1/n) the same for every n, so Φ = a^(1/n) v^(2(n−1)/n)/g is the same at each v", kShockA)},
                 {"local_slope_half_decades", kSlopeHalfDecades}};
  return out;
}

}  // namespace gp::figures
