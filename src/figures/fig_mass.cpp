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

// c(z) of the columns of one mass ratio μ (fractions f, the pristine f = 0 shared by every μ) on
// common depths, log-spaced 16 per decade over the fit range.
struct Curves {
  double ratio = 0;
  std::vector<std::string> names;
  std::vector<double> fractions, mean_mass, depths;
  std::vector<std::vector<double>> c;  // c[fraction][depth]
  json stopped = json::array();        // runs that ended with a named stop instead of c(z)
};
Curves mass_curves(int dim, double ratio, const FigureConfig& cfg, const RunSet& runs) {
  Curves out;
  out.ratio = ratio;
  for (double f : cfg.mass_fractions) {
    const auto& name = mass_run(dim, f, ratio);
    if (!runs.ok(name)) {
      out.stopped.push_back({{"run", name}, {"fraction", f}, {"error", runs.at(name).error}});
      continue;
    }
    const Simulation& s = runs.sim(name);
    const auto& an = s.scene().analysis;
    if (out.depths.empty()) out.depths = log_spaced_depths(an.fit_from, an.fit_to, 16);
    std::vector<double> cz;
    for (double z : out.depths) cz.push_back(s.speed_at(z).c);
    out.c.push_back(cz);
    out.names.push_back(name), out.fractions.push_back(f);
    out.mean_mass.push_back(f > 0 ? s.defects().mean_mass : s.scene().physics.mass);
  }
  return out;
}

// The collapse of one ratio's curves: spreads of m̄^(1/3) c and of c, and the best exponent q.
// q's standard error: the per-depth values scatter by depth_sd, and each c(z) window z(1 ± 0.2)
// spans log10(1.2/0.8) × 16 ≈ 2.8 neighbouring depths, so about depths/2.8 of them are independent.
struct Collapse {
  CurveSpread scaled, unscaled;
  BestExponent exponent;
  double q_err = NAN;
};
Collapse collapse_of(const Curves& cv) {
  Collapse out;
  std::vector<std::vector<double>> scaled = cv.c;
  for (std::size_t f = 0; f < scaled.size(); ++f)
    for (auto& x : scaled[f]) x *= std::cbrt(cv.mean_mass[f]);
  out.scaled = curve_spread(scaled);
  out.unscaled = curve_spread(cv.c);
  out.exponent = best_collapse_exponent(cv.mean_mass, cv.c);
  if (out.exponent.depths > 1) out.q_err = out.exponent.depth_sd / std::sqrt(std::max(1.0, out.exponent.depths / 2.8));
  return out;
}

json collapse_json(const Curves& cv, const Collapse& cl) {
  return {{"mass_ratio", cv.ratio}, {"fractions", cv.fractions}, {"mean_mass", cv.mean_mass}, {"runs", cv.names},
          {"spread_rel", cl.scaled.max_rel}, {"spread_rel_rms", cl.scaled.rms_rel}, {"depths", cl.scaled.depths},
          {"spread_rel_unscaled", cl.unscaled.max_rel}, {"spread_rel_unscaled_rms", cl.unscaled.rms_rel},
          {"collapse_exponent", {{"q", num(cl.exponent.q)}, {"q_err", num(cl.q_err)}, {"depth_sd", num(cl.exponent.depth_sd)},
                                 {"depths", cl.exponent.depths}, {"predicted", 1.0 / 3.0},
                                 {"definition", "q minimising the spread of m̄^q c: −(slope of ln c against ln m̄ at each depth, pooled)"}}},
          {"stopped", cv.stopped}};
}

// Markers of c (scale 1) or m̄^(1/3) c for each fraction of a ratio's curves, at the measured depths.
void draw_curves(const Curves& cv, const RunSet& runs, bool scaled, plot::Panel& panel) {
  for (std::size_t f = 0; f < cv.names.size(); ++f) {
    const Simulation& s = runs.sim(cv.names[f]);
    const double m = cv.mean_mass[f];
    panel.series.push_back(speed_points(s, fmt::format("{:g} replaced (m̄ = {:.3f})", cv.fractions[f], m), plot::nth_colour(int(f)),
                                        marker(int(f)), scaled ? std::cbrt(m) : 1.0));
  }
}

}  // namespace

FigureResult figure_mass_collapse(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig11";
  out.file = "fig11_mass_scaled_speed.png";
  // Above: c(z) as measured; below: m̄^(1/3) c(z), which Eq. (18) predicts to be one curve.
  plot::Panel a, b, c, d;  // a, b: 2D (unscaled, scaled); c, d: 1D
  for (auto* p : {&a, &b, &c, &d}) {
    p->logx = p->logy = true;
    p->legend_at = plot::Panel::Corner::TopLeft;
    p->notes_at = plot::Panel::Corner::BottomRight;
    p->text_scale = 0.8;
    p->room_top = 0.5;
  }
  // The panels of a column share their depth axis: only the lower one is labelled, so the lower
  // panel's title has the room above it.
  a.vx0 = b.vx0 = 0.08, a.vx1 = b.vx1 = 0.48, c.vx0 = d.vx0 = 0.58, c.vx1 = d.vx1 = 0.98;
  a.vy0 = c.vy0 = 0.57, a.vy1 = c.vy1 = 0.93, b.vy0 = d.vy0 = 0.11, b.vy1 = d.vy1 = 0.46;
  a.ylabel = "c (rows per τ)", c.ylabel = "c (grains per τ)";
  b.ylabel = "m̄#u1/3#d c (rows per τ)", d.ylabel = "m̄#u1/3#d c (grains per τ)";
  b.xlabel = "depth z (rows)";
  d.xlabel = "depth z (grains)";
  a.title = fmt::format("(a) 2D, W = 8 × {} rows (relaxed): c", cfg.rows_defects);
  b.title = "(b) 2D: m̄#u1/3#d c (Eq. 18)";
  c.title = fmt::format("(c) 1D, {} grains (exact): c", cfg.grains_1d);
  d.title = "(d) 1D: m̄#u1/3#d c (Eq. 18)";
  const Curves cv2 = mass_curves(2, cfg.mass_ratio, cfg, runs), cv1 = mass_curves(1, cfg.mass_ratio, cfg, runs);
  const Collapse c2 = collapse_of(cv2), c1 = collapse_of(cv1);
  draw_curves(cv2, runs, false, a), draw_curves(cv2, runs, true, b);
  draw_curves(cv1, runs, false, c), draw_curves(cv1, runs, true, d);
  a.notes = {fmt::format("spread of c: max {:.1f} %", 100 * c2.unscaled.max_rel)};
  c.notes = {fmt::format("spread of c: max {:.1f} %", 100 * c1.unscaled.max_rel)};
  b.notes = {fmt::format("spread of m̄#u1/3#d c: max {:.2f} %, rms {:.2f} %", 100 * c2.scaled.max_rel, 100 * c2.scaled.rms_rel),
             fmt::format("best q of m̄#uq#d c: {:.3f} ± {:.3f}", c2.exponent.q, c2.q_err)};
  d.notes = {fmt::format("spread of m̄#u1/3#d c: max {:.2f} %, rms {:.2f} %", 100 * c1.scaled.max_rel, 100 * c1.scaled.rms_rel),
             fmt::format("best q of m̄#uq#d c: {:.3f} ± {:.3f}", c1.exponent.q, c1.q_err)};
  plot::Figure f;
  f.width = 1400, f.height = 1100;
  f.panels = {a, b, c, d};
  f.caption = fmt::format("Fig. 11: n = 5/2, a = 1e4, v_impact = 0.01; defect grains have mass {:g} m; τ: the model's time unit;\n"
                          "spread = (max − min)/mean over the curves at each depth of the fit range",
                          cfg.mass_ratio);
  write_png(f, dir, out.file);
  json relax = json::array();
  for (const auto& name : cv2.names)
    if (runs.sim(name).defects().relaxed) {
      const auto& r = runs.sim(name).defects().relaxation;
      relax.push_back({{"run", name}, {"net_force_after", r.force_residual}, {"residual_ke_watch", r.ke_watch_max},
                       {"relaxation_time", r.hold_time + r.ramp_time}});
    }
  out.numbers = {{"file", out.file},
                 {"mass_ratio", cfg.mass_ratio},
                 {"2d", collapse_json(cv2, c2)},
                 {"1d", collapse_json(cv1, c1)},
                 {"relaxation_2d", relax},
                 {"c0", "c0(z) of mass-defect columns uses the mean mass m̄ (Eq. 18)"},
                 {"paper", "m̄^(1/3) c collapses onto one curve (Eq. 18, n = 5/2)"}};
  return out;
}

FigureResult figure_mass_ratios(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "mass_ratios";
  out.file = "mass_ratios_collapse.png";
  // Each column's c(z) over the pristine column's, averaged over the depths, against its mean mass:
  // Eq. (18) puts every point of every ratio on m̄^(−1/3).
  plot::Panel a, b;
  a.vx0 = 0.08, a.vx1 = 0.48, b.vx0 = 0.58, b.vx1 = 0.97;
  a.vy0 = b.vy0 = 0.19, a.vy1 = b.vy1 = 0.88;
  for (auto* p : {&a, &b}) {
    p->logx = p->logy = true;
    p->xlabel = "mean grain mass m̄ (m)";
    p->ylabel = "c / c#dpristine#u  (mean over depths)";
    p->legend_at = plot::Panel::Corner::TopRight;
    p->notes_at = plot::Panel::Corner::BottomLeft;
    p->room_top = 0.9;  // six legend lines above the data
    p->room_bottom = 0.6;
    p->text_scale = 0.85;
  }
  a.title = fmt::format("(a) 2D, W = 8, {} rows", cfg.rows_defects);
  b.title = fmt::format("(b) 1D, {} grains", cfg.grains_1d);
  json by_dim = json::object();
  for (int dim : {2, 1}) {
    plot::Panel& p = dim == 2 ? a : b;
    json per_ratio = json::array();
    std::vector<double> all_mass;
    std::vector<std::vector<double>> all_c;
    double m_lo = 1, m_hi = 1;
    std::vector<std::string> stopped_notes;  // runs whose fastest row could not be followed (figures.json says why)
    int k = 0;
    for (double mu : cfg.mass_ratios) {
      const Curves cv = mass_curves(dim, mu, cfg, runs);
      const Collapse cl = collapse_of(cv);
      per_ratio.push_back(collapse_json(cv, cl));
      plot::Series pts;
      pts.style = plot::Style::Markers;
      pts.colour = plot::nth_colour(k);
      pts.marker = marker(k);
      pts.marker_scale = 1.0;
      pts.label = fmt::format("μ = {:g}: q = {:.3f} ± {:.3f}", mu, cl.exponent.q, cl.q_err);
      if (!cv.stopped.empty()) pts.label += fmt::format(" ({} stopped)", cv.stopped.size());
      // Ratio to the pristine curve (f = 0, first) at each depth; its mean and standard deviation.
      for (std::size_t f = 1; f < cv.c.size() && !cv.c.empty() && cv.fractions[0] == 0; ++f) {
        double sum = 0, sum2 = 0;
        int n = 0;
        for (std::size_t i = 0; i < cv.depths.size(); ++i) {
          const double r = cv.c[f][i] / cv.c[0][i];
          if (std::isfinite(r)) sum += r, sum2 += r * r, ++n;
        }
        if (n < 2) continue;
        const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
        pts.x.push_back(cv.mean_mass[f]), pts.y.push_back(mean), pts.y_err.push_back(sd);
        m_lo = std::min(m_lo, cv.mean_mass[f]), m_hi = std::max(m_hi, cv.mean_mass[f]);
      }
      if (!pts.x.empty()) p.series.push_back(pts);
      if (!cv.stopped.empty()) {
        std::string fs;
        for (const auto& st : cv.stopped) fs += (fs.empty() ? "" : ", ") + fmt::format("{:g}", st["fraction"].get<double>());
        stopped_notes.push_back(fmt::format("μ = {:g}, f = {}: stopped (no c(z))", mu, fs));
      }
      for (std::size_t f = 0; f < cv.c.size(); ++f)
        if (cv.fractions[f] > 0 || all_c.empty()) all_mass.push_back(cv.mean_mass[f]), all_c.push_back(cv.c[f]);
      ++k;
    }
    for (auto [q, style, label] : {std::tuple{1.0 / 3.0, 1, "m̄#u−1/3#d (Eq. 18)"}, std::tuple{0.5, 2, "m̄#u−1/2#d (inertia, load not counted)"}}) {
      plot::Series line;
      line.colour = style == 1 ? plot::Black : plot::Grey;
      line.line_style = style;
      line.label = label;
      for (int i = 0; i <= 20; ++i) {
        const double m = 0.9 * m_lo * std::pow(1.1 * m_hi / (0.9 * m_lo), i / 20.0);
        line.x.push_back(m), line.y.push_back(std::pow(m, -q));
      }
      p.series.insert(p.series.begin(), line);
    }
    const BestExponent pooled = best_collapse_exponent(all_mass, all_c);
    const double pooled_err = pooled.depths > 1 ? pooled.depth_sd / std::sqrt(std::max(1.0, pooled.depths / 2.8)) : NAN;
    p.notes = {fmt::format("all ratios: q = {:.3f} ± {:.3f} (Eq. 18: 1/3)", pooled.q, pooled_err), "error bars: sd over depths"};
    p.notes.insert(p.notes.end(), stopped_notes.begin(), stopped_notes.end());
    by_dim[fmt::format("{}d", dim)] = {{"by_ratio", per_ratio},
                                       {"all_ratios", {{"q", num(pooled.q)}, {"q_err", num(pooled_err)}, {"depths", pooled.depths},
                                                       {"mean_mass", all_mass}}}};
  }
  plot::Figure f;
  f.width = 1400, f.height = 760;
  f.panels = {a, b};
  f.caption = fmt::format("light (μ < 1) and heavy (μ > 1) defects: a fraction f = {} of the grains of mass μ m; n = 5/2, a = 1e4, "
                          "v_impact = 0.01;\nc/c_pristine at the depths of the fit range; stopped: the paper's front (the fastest row) "
                          "stayed at the surface, see figures.json",
                          [&] {
                            std::string s;
                            for (double x : cfg.mass_fractions)
                              if (x > 0) s += (s.empty() ? "" : ", ") + fmt::format("{:g}", x);
                            return s;
                          }());
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file}, {"ratios", cfg.mass_ratios}, {"fractions", cfg.mass_fractions}};
  out.numbers.update(by_dim);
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
                                                 : fmt::format("(b) {:g} of mass {:g} m (pale grains)", f, cfg.mass_ratio)});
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
