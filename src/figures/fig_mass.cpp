// Figs. 10 and 11: columns with bimodal mass defects — a picture, and the
// mass-scaled speed m̄^(1/3) c(z), which Eq. (18) predicts to collapse.
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "figures/column_picture.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

namespace {

// The exponent q for which m̄^q c collapses best: at each depth, least squares of ln c against ln m̄
// over the fractions; q = −(pooled slope). Eq. (18) predicts q = 1/3 for n = 5/2. Also the standard
// deviation of the per-depth slopes (neighbouring depths share data through the z(1 ± window) windows).
struct BestExponent {
  double q = NAN, depth_sd = NAN;
  int depths = 0;
};
BestExponent best_collapse_exponent(const std::vector<double>& mean_mass, const std::vector<std::vector<double>>& c) {
  BestExponent out;
  if (c.size() < 2) return out;
  double xm = 0;
  for (double m : mean_mass) xm += std::log(m);
  xm /= double(mean_mass.size());
  double num = 0, den = 0;
  std::vector<double> per_depth;
  for (std::size_t z = 0; z < c.front().size(); ++z) {
    double ym = 0;
    bool ok = true;
    for (const auto& cf : c) ok = ok && z < cf.size() && cf[z] > 0 && std::isfinite(cf[z]);
    if (!ok) continue;
    for (const auto& cf : c) ym += std::log(cf[z]);
    ym /= double(c.size());
    double n1 = 0, d1 = 0;
    for (std::size_t f = 0; f < c.size(); ++f) {
      const double x = std::log(mean_mass[f]) - xm;
      n1 += x * (std::log(c[f][z]) - ym), d1 += x * x;
    }
    if (!(d1 > 0)) continue;
    num += n1, den += d1;
    per_depth.push_back(-n1 / d1);
  }
  out.depths = int(per_depth.size());
  if (!(den > 0)) return out;
  out.q = -num / den;
  if (per_depth.size() > 1) {
    double m = 0, v = 0;
    for (double q : per_depth) m += q;
    m /= double(per_depth.size());
    for (double q : per_depth) v += (q - m) * (q - m);
    out.depth_sd = std::sqrt(v / double(per_depth.size() - 1));
  }
  return out;
}

struct Collapse {
  std::vector<std::string> names;
  std::vector<double> fractions, mean_mass;
  CurveSpread scaled, unscaled;
  BestExponent exponent;
  json to_json() const {
    return {{"fractions", fractions}, {"mean_mass", mean_mass},
            {"spread_rel", scaled.max_rel}, {"spread_rel_rms", scaled.rms_rel}, {"depths", scaled.depths},
            {"spread_rel_unscaled", unscaled.max_rel}, {"spread_rel_unscaled_rms", unscaled.rms_rel},
            {"collapse_exponent", {{"q", num(exponent.q)}, {"depth_sd", num(exponent.depth_sd)}, {"depths", exponent.depths},
                                   {"predicted", 1.0 / 3.0},
                                   {"definition", "q minimising the spread of m̄^q c: −(slope of ln c against ln m̄ at each depth, pooled)"}}}};
  }
};

// m̄^(1/3) c on common depths for each fraction, and the spread of the curves.
Collapse collapse(int dim, const FigureConfig& cfg, const RunSet& runs, plot::Panel& panel) {
  Collapse out;
  std::vector<std::vector<double>> scaled, unscaled;
  int k = 0;
  for (double f : cfg.mass_fractions) {
    const auto& name = mass_run(dim, f);
    if (!runs.ok(name)) continue;
    const Simulation& s = runs.sim(name);
    const double mbar = f > 0 ? s.defects().mean_mass : s.scene().physics.mass;
    const auto& an = s.scene().analysis;
    const auto depths = log_spaced_depths(an.fit_from, an.fit_to, 16);
    std::vector<double> cs, cu;
    for (double z : depths) {
      const double c = s.speed_at(z).c;
      cu.push_back(c), cs.push_back(std::cbrt(mbar) * c);
    }
    scaled.push_back(cs), unscaled.push_back(cu);
    out.names.push_back(name), out.fractions.push_back(f), out.mean_mass.push_back(mbar);
    const auto colour = plot::nth_colour(k);
    panel.series.push_back(speed_points(s, fmt::format("{:g} replaced (m̄ = {:.3f})", f, mbar), colour, marker(k), std::cbrt(mbar)));
    plot::Series raw = speed_points(s, "", colour, "·", 1.0);
    raw.marker_scale = 0.9;
    if (f > 0) panel.series.push_back(raw);
    ++k;
  }
  out.scaled = curve_spread(scaled);
  out.unscaled = curve_spread(unscaled);
  out.exponent = best_collapse_exponent(out.mean_mass, unscaled);
  return out;
}

}  // namespace

FigureResult figure_mass_collapse(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig11";
  out.file = "fig11_mass_scaled_speed.png";
  plot::Panel a, b;
  a.vx0 = 0.08, a.vx1 = 0.48, b.vx0 = 0.57, b.vx1 = 0.97;
  a.vy0 = b.vy0 = 0.18, a.vy1 = b.vy1 = 0.88;
  for (auto* p : {&a, &b}) {
    p->logx = p->logy = true;
    p->ylabel = "m̄#u1/3#d c (dots: c unscaled)";
    p->legend_at = plot::Panel::Corner::TopLeft;
    p->notes_at = plot::Panel::Corner::BottomRight;
    p->text_scale = 0.85;
  }
  a.xlabel = "depth z (rows)";
  b.xlabel = "depth z (grains)";
  a.title = fmt::format("(a) 2D, W = 8, {} rows (relaxed)", cfg.rows_defects);
  b.title = fmt::format("(b) 1D, {} grains (exact sum rule)", cfg.grains_1d);
  const Collapse c2 = collapse(2, cfg, runs, a);
  const Collapse c1 = collapse(1, cfg, runs, b);
  a.notes = {fmt::format("spread of m̄#u1/3#d c: max {:.2f} %, rms {:.2f} %", 100 * c2.scaled.max_rel, 100 * c2.scaled.rms_rel),
             fmt::format("unscaled c: max {:.1f} %", 100 * c2.unscaled.max_rel)};
  b.notes = {fmt::format("spread of m̄#u1/3#d c: max {:.2f} %, rms {:.2f} %", 100 * c1.scaled.max_rel, 100 * c1.scaled.rms_rel),
             fmt::format("unscaled c: max {:.1f} %", 100 * c1.unscaled.max_rel)};
  plot::Figure f;
  f.width = 1400, f.height = 720;
  f.panels = {a, b};
  f.caption = fmt::format("Fig. 11: n = 5/2, a = 1e4, v_impact = 0.01; defect grains have mass {:g} m;\nspread = (max − min)/mean "
                          "over the curves at each depth of the fit range",
                          cfg.mass_ratio);
  write_png(f, dir, out.file);
  json relax = json::array();
  for (const auto& name : c2.names)
    if (runs.sim(name).defects().relaxed) {
      const auto& r = runs.sim(name).defects().relaxation;
      relax.push_back({{"run", name}, {"net_force_after", r.force_residual}, {"residual_ke_watch", r.ke_watch_max},
                       {"relaxation_time", r.hold_time + r.ramp_time}});
    }
  out.numbers = {{"file", out.file},
                 {"mass_ratio", cfg.mass_ratio},
                 {"2d", c2.to_json()},
                 {"1d", c1.to_json()},
                 {"relaxation_2d", relax},
                 {"c0", "c0(z) of mass-defect columns uses the mean mass m̄ (Eq. 18)"},
                 {"paper", "m̄^(1/3) c collapses onto one curve (Eq. 18, n = 5/2)"}};
  return out;
}

FigureResult figure_mass_picture(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir,
                                 const ColumnRenderer& renderer) {
  FigureResult out;
  out.key = "fig10";
  out.file = "fig10_columns_mass_defects.png";
  const int rows = 28;
  const double f_show = cfg.mass_fractions.size() > 2 ? cfg.mass_fractions[2] : cfg.mass_fractions.back();
  plot::Figure fig;
  fig.width = 800, fig.height = 900;
  json numbers = {{"file", out.file}};
  const ColumnModel* pristine = runs.ok(mass_run(2, 0)) ? &runs.sim(mass_run(2, 0)).model() : nullptr;
  std::vector<ColumnPicture> pictures;
  int i = 0;
  for (double f : {0.0, f_show}) {
    if (!runs.ok(mass_run(2, f))) continue;
    const auto& m = runs.sim(mass_run(2, f)).model();
    const double m0 = runs.sim(mass_run(2, f)).scene().physics.mass;
    plot::Panel p = column_picture(m, rows, [&](std::size_t g) { return m.mass[g] != m0 ? plot::Blue : plot::SkyBlue; },
                                   f == 0 ? "(a) pristine" : fmt::format("(b) {:g} of the grains of mass {:g}", f, cfg.mass_ratio));
    p.vx0 = 0.05 + 0.48 * i, p.vx1 = p.vx0 + 0.42, p.vy0 = 0.1, p.vy1 = 0.93;
    fig.panels.push_back(p);
    pictures.push_back({rest_snapshot(m, m0), f == 0 ? "(a) pristine"
                                                 : fmt::format("(b) {:g} of mass {:g} m (thick rings)", f, cfg.mass_ratio)});
    if (f > 0 && pristine && pristine->grain_count() == m.grain_count()) {
      // How far grains sit from the pristine lattice once the row's common shift is removed.
      double worst = 0;
      for (int r = 1; r < m.rows; ++r) {
        double mx = 0, mz = 0;
        for (int j = 0; j < m.width; ++j) {
          const std::size_t g = std::size_t(r) * m.width + j;
          mx += m.x0[g] - pristine->x0[g], mz += m.z0[g] - pristine->z0[g];
        }
        mx /= m.width, mz /= m.width;
        for (int j = 0; j < m.width; ++j) {
          const std::size_t g = std::size_t(r) * m.width + j;
          worst = std::max(worst, std::hypot(m.x0[g] - pristine->x0[g] - mx, m.z0[g] - pristine->z0[g] - mz));
        }
      }
      numbers["max_offset_from_lattice_within_rows"] = worst;
      double shift = 0;
      for (int r = 1; r < m.rows; ++r) {
        double mx = 0;
        for (int j = 0; j < m.width; ++j) mx += m.x0[std::size_t(r) * m.width + j] - pristine->x0[std::size_t(r) * m.width + j];
        shift = std::max(shift, std::fabs(mx / m.width));
      }
      numbers["max_sideways_row_shift"] = shift;
      numbers["mean_mass"] = runs.sim(mass_run(2, f)).defects().mean_mass;
    }
    ++i;
  }
  fig.caption = "Fig. 10: top rows at rest; dark = defect mass; positions stay on the lattice to within the offset in figures.json";
  if (renderer)
    renderer(pictures, rows, dir / out.file);
  else
    write_png(fig, dir, out.file);
  numbers["drawn_by"] = renderer ? "grainpulse renderer" : "PLplot";
  out.numbers = numbers;
  return out;
}

}  // namespace gp::figures
