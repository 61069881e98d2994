// Figs. 1, 2 and 9: columns with voids — pictures, kinetic energy vs depth,
// and the pulse speed c(z) with its prefactor against 1 − ε.
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "figures/column_picture.hpp"

namespace gp::figures {

namespace {

json relaxation_json(const DefectReport& d) {
  const auto& r = d.relaxation;
  return {{"voids", d.voids},
          {"void_fraction", d.void_fraction},
          {"relaxation_time", r.hold_time + r.ramp_time},
          {"row_corrections", r.row_corrections},
          {"net_force_after", r.force_residual},
          {"ke_at_damping_off", r.ke_at_damping_off},
          {"residual_ke_watch", r.ke_watch_max},
          {"watch_time", r.watch_time},
          {"max_bond_change", r.max_bond_change},
          {"min_void_gap", num(r.min_void_gap < 1e299 ? r.min_void_gap : NAN)},
          {"void_closed", r.void_closed},
          {"reorganised", r.reorganised}};
}

double front_depth_at(const Simulation& sim, double t) {
  double best = 0, dt = INFINITY;
  for (const auto& f : sim.front_track())
    if (std::fabs(f.time - t) < dt) dt = std::fabs(f.time - t), best = f.depth;
  return best;
}

}  // namespace

FigureResult figure_voids(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig9";
  out.file = "fig9_voids_c_vs_z_2d.png";
  plot::Panel a, b;
  a.vx0 = 0.08, a.vx1 = 0.56, b.vx0 = 0.66, b.vx1 = 0.97;
  a.vy0 = b.vy0 = 0.18, a.vy1 = b.vy1 = 0.88;
  a.logx = a.logy = true;
  a.xlabel = "depth z (rows)";
  a.ylabel = "pulse speed c (rows / time)";
  a.title = "(a) c(z), lines: best fits c = A z#ub#d";
  b.xlabel = "1 − ε";
  b.ylabel = "A / A#d0#u  (exponent held at 1/6)";
  b.title = "(b) prefactor";
  a.legend_at = plot::Panel::Corner::TopLeft;
  a.notes_at = plot::Panel::Corner::BottomRight;
  std::vector<double> eps, A, A_err, one_minus;
  json free_fits = json::array(), relax = json::array(), refused = json::array();
  double A0 = NAN, A0_free = NAN;
  int k = 0;
  for (double e : cfg.void_fractions) {
    const auto& name = void_run(e);
    if (!runs.ok(name)) {
      refused.push_back({{"eps", e}, {"error", runs.at(name).error}});
      continue;
    }
    const Simulation& s = runs.sim(name);
    const double e_actual = e > 0 ? s.defects().void_fraction : 0.0;
    const auto& an = s.scene().analysis;
    std::vector<double> z, c;
    profile_in_range(s, an.fit_from, an.fit_to, z, c);
    const auto P = prefactor_at_fixed_exponent(z, c, 1.0 / 6.0);
    const auto fit = s.fit();
    if (e == 0) A0 = P.A, A0_free = std::exp(fit.intercept);
    eps.push_back(e_actual), A.push_back(P.A), A_err.push_back(P.A_err);
    const auto colour = plot::nth_colour(k);
    a.series.push_back(speed_points(s, fmt::format("ε = {:.2f} %", 100 * e_actual), colour, marker(k)));
    a.series.push_back(power_line(std::exp(fit.intercept), fit.slope, fit.from, fit.to, "", colour));
    free_fits.push_back({{"eps", e_actual}, {"slope", fit.slope}, {"slope_err", fit.slope_err}, {"A", std::exp(fit.intercept)},
                         {"fit_range", {fit.from, fit.to}}, {"A_fixed_exponent", P.A}, {"A_fixed_exponent_err", P.A_err}});
    if (e > 0) relax.push_back(relaxation_json(s.defects()));
    ++k;
  }
  std::vector<double> rel;
  for (std::size_t i = 0; i < A.size(); ++i) rel.push_back(A[i] / A0), one_minus.push_back(1.0 - eps[i]);
  const LinearFit lf = linear_fit(one_minus, rel);
  // The paper's protocol: A of the free-exponent fit c = A z^b, relative to the pristine column's.
  std::vector<double> rel_free;
  for (const auto& ff : free_fits) rel_free.push_back(ff["A"].get<double>() / A0_free);
  const LinearFit lf_free = linear_fit(one_minus, rel_free);
  {
    plot::Series pts;
    pts.label = "measured";
    pts.style = plot::Style::Markers;
    pts.colour = plot::Blue;
    pts.x = one_minus, pts.y = rel;
    b.series.push_back(pts);
    plot::Series line, paper, indep;
    line.label = fmt::format("fit: {:.3f} + {:.3f}(1 − ε), R#u2#d = {:.3f}", lf.intercept, lf.slope, lf.r2);
    line.colour = plot::Blue;
    paper.label = "paper: A/A#d0#u = 1 − ε";
    paper.colour = plot::Black;
    paper.line_style = 2;
    indep.label = "independent calc.: 1 − 1.2ε";
    indep.colour = plot::Vermilion;
    indep.line_style = 3;
    for (double x : {0.86, 1.0}) {
      line.x.push_back(x), line.y.push_back(lf.intercept + lf.slope * x);
      paper.x.push_back(x), paper.y.push_back(x);
      indep.x.push_back(x), indep.y.push_back(1.0 - 1.2 * (1.0 - x));
    }
    b.series.push_back(line), b.series.push_back(paper), b.series.push_back(indep);
    b.xmin = 0.86, b.xmax = 1.005, b.ymin = 0.70, b.ymax = 1.03;  // room below the data for the legend
    b.legend_at = plot::Panel::Corner::BottomRight;  // the data run along the diagonal: keep the corners for text
    b.notes = {fmt::format("A/A#d0#u ≈ 1 − {:.2f}ε", lf.slope)};
    b.notes_at = plot::Panel::Corner::TopLeft;
  }
  a.text_scale = b.text_scale = 0.85;
  plot::Figure f;
  f.width = 1400, f.height = 720;
  f.panels = {a, b};
  f.caption = fmt::format("Fig. 9: 2D, W = 8, {} rows, n = 5/2, a = 1e4, v_impact = 0.01;\nvoids semirandom (one per block of "
                          "1/(εW) rows, none touching, none in the top 3 rows), damped relaxation",
                          cfg.rows_defects);
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file},
                 {"void_prefactor",
                  {{"eps", eps},
                   {"prefactor", A},
                   {"prefactor_err", A_err},
                   {"prefactor_rel", rel},
                   {"exponent_held_at", 1.0 / 6.0},
                   {"linear_fit",
                    {{"x", "1 - eps"},
                     {"y", "A/A0"},
                     {"slope", lf.slope},
                     {"slope_err", lf.slope_err},
                     {"intercept", lf.intercept},
                     {"intercept_err", lf.intercept_err},
                     {"r2", lf.r2},
                     {"points", lf.points}}},
                   {"paper", {{"claim", "c ∝ (1 − ε) z^(1/6), ε ≤ 12.5 %"}, {"slope", 1.0}, {"intercept", 0.0}}},
                   {"independent", {{"claim", "A/A0 ≈ 1 − 1.2 ε (W = 8, H = 1000)"}, {"slope", 1.2}, {"intercept", -0.2}}},
                   {"free_exponent_fits", free_fits},
                   {"free_exponent_linear_fit",
                    {{"x", "1 - eps"},
                     {"y", "A/A0, A of the free-exponent fit c = A z^b (the paper's protocol)"},
                     {"prefactor_rel", rel_free},
                     {"slope", lf_free.slope},
                     {"slope_err", lf_free.slope_err},
                     {"intercept", lf_free.intercept},
                     {"r2", lf_free.r2},
                     {"points", lf_free.points}}},
                   {"relaxation", relax},
                   {"refused", refused}}}};
  return out;
}

FigureResult figure_ke_profile(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig2";
  out.file = "fig2_kinetic_energy_vs_depth.png";
  const Simulation& sv = runs.sim(ke_profile_run());
  const Simulation* sp = runs.ok(ke_profile_pristine_run()) ? &runs.sim(ke_profile_pristine_run()) : nullptr;
  plot::Panel p;
  p.logy = true;
  p.xlabel = "depth z (rows)";
  p.ylabel = "kinetic energy per grain";
  p.title = fmt::format("Fig. 2: kinetic energy vs depth, 2D, ε = {:.1f} % voids, v#dimpact#u = {:g}, n = 5/2",
                        100 * sv.defects().void_fraction, cfg.fig2_v);
  json times = json::array();
  double kmax = 0;
  const auto& pv = sv.kinetic_profiles();
  for (std::size_t i = 0; i < pv.size(); ++i) {
    const auto colour = plot::nth_colour(int(i));
    plot::Series s;
    s.label = fmt::format("t = {:g}", pv[i].requested_time);
    s.colour = colour;
    s.line_width = 1.5;
    for (std::size_t z = 0; z < pv[i].ke_by_depth.size(); ++z) s.x.push_back(double(z)), s.y.push_back(pv[i].ke_by_depth[z]);
    for (double x : s.y) kmax = std::max(kmax, x);
    p.series.push_back(s);
    // Where is the energy: in the pulse (within 40 rows behind to 10 ahead of the front) or behind it?
    const double front = front_depth_at(sv, pv[i].time);
    auto split = [&](const std::vector<double>& ke, double fr) {
      double pulse = 0, behind = 0, total = 0;
      for (std::size_t z = 0; z < ke.size(); ++z) {
        total += ke[z];
        if (z >= fr - 40 && z <= fr + 10) pulse += ke[z];
        else if (z < fr - 40) behind += ke[z];
      }
      return std::pair<double, double>{total > 0 ? pulse / total : 0, total > 0 ? behind / total : 0};
    };
    auto [pulse_v, behind_v] = split(pv[i].ke_by_depth, front);
    json row = {{"t", pv[i].time}, {"front_depth", front}, {"pulse_fraction", pulse_v}, {"behind_fraction", behind_v}};
    if (sp && i < sp->kinetic_profiles().size()) {
      const auto& pp = sp->kinetic_profiles()[i];
      plot::Series s2;
      s2.label = i == 0 ? "pristine column (dashed)" : "";
      s2.colour = colour;
      s2.line_style = 2;
      s2.line_width = 1.0;
      for (std::size_t z = 0; z < pp.ke_by_depth.size(); ++z) s2.x.push_back(double(z)), s2.y.push_back(pp.ke_by_depth[z]);
      for (double x : s2.y) kmax = std::max(kmax, x);
      p.series.push_back(s2);
      const double fp = front_depth_at(*sp, pp.time);
      auto [pulse_p, behind_p] = split(pp.ke_by_depth, fp);
      row["pristine"] = {{"front_depth", fp}, {"pulse_fraction", pulse_p}, {"behind_fraction", behind_p}};
    }
    times.push_back(row);
  }
  p.ymax = 1e3 * kmax, p.ymin = kmax * 1e-9;  // three empty decades on top for the legend: the pulses run to the right edge
  p.legend_at = plot::Panel::Corner::TopRight;
  if (!times.empty())
    p.notes = {fmt::format("t = {:.3g}: {:.0f} % of the KE in the pulse, {:.0f} % behind it",
                           times.back()["t"].get<double>(), 100 * times.back()["pulse_fraction"].get<double>(),
                           100 * times.back()["behind_fraction"].get<double>())};
  if (!times.empty() && times.back().contains("pristine"))
    p.notes.push_back(fmt::format("pristine: {:.0f} % in the pulse, {:.0f} % behind",
                                  100 * times.back()["pristine"]["pulse_fraction"].get<double>(),
                                  100 * times.back()["pristine"]["behind_fraction"].get<double>()));
  p.notes_at = plot::Panel::Corner::TopLeft;  // above the curves, beside the legend
  plot::Figure f;
  f.panels = {p};
  f.caption = "pulse = rows from 40 behind to 10 ahead of the tracked front; mean over the grains of each row";
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file}, {"times", times}, {"void_fraction", sv.defects().void_fraction},
                 {"paper", "a large fraction of the pulse energy is converted into random motion near the surface"}};
  return out;
}

FigureResult figure_void_picture(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir,
                                 const ColumnRenderer& renderer) {
  FigureResult out;
  out.key = "fig1";
  out.file = "fig1_columns_pristine_and_voids.png";
  const int rows = 28;
  plot::Figure f;
  f.width = 1100, f.height = 900;
  std::vector<std::pair<std::string, std::string>> cols = {{void_run(0), "(a) pristine"}};
  const double e_max = cfg.void_fractions.back();
  cols.push_back({void_run(0.05), "(b) ε = 5 %"});
  cols.push_back({void_run(e_max), fmt::format("(c) ε = {:g} %", 100 * e_max)});
  json shown = json::array();
  std::vector<ColumnPicture> pictures;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (!runs.ok(cols[i].first)) continue;
    const auto& m = runs.sim(cols[i].first).model();
    const auto load = relative_static_load(m);
    auto colour = [&](std::size_t g) {
      return load[g] < 0.7 ? plot::Blue : load[g] > 1.3 ? plot::Vermilion : plot::SkyBlue;
    };
    plot::Panel p = column_picture(m, rows, colour, cols[i].second);
    p.vx0 = 0.03 + 0.33 * i, p.vx1 = p.vx0 + 0.28, p.vy0 = 0.1, p.vy1 = 0.93;
    f.panels.push_back(p);
    // The renderer's header is plain ASCII (stb_easy_font): "eps" for ε.
    std::string title = cols[i].second;
    if (const auto at = title.find("ε"); at != std::string::npos) title.replace(at, std::string("ε").size(), "eps");
    pictures.push_back({rest_snapshot(m, runs.sim(cols[i].first).scene().physics.mass), title + (i ? " voids" : "")});
    int under = 0, over = 0, n = 0;
    for (std::size_t g = 0; g < m.grain_count(); ++g)
      if (m.present[g] && m.inv_mass[g] > 0) n++, under += load[g] < 0.7, over += load[g] > 1.3;
    shown.push_back({{"run", cols[i].first}, {"grains_under_0.7_load", double(under) / n}, {"grains_over_1.3_load", double(over) / n}});
  }
  f.caption = fmt::format("Fig. 1: top {} rows of W = 8 columns at rest;\ncolour = static load / row mean: dark blue < 0.7, "
                          "light 0.7–1.3, red > 1.3; grey rings = voids",
                          rows);
  // With the project's renderer: the columns as `grainpulse run` draws them (force chains coloured
  // by the static contact force, voids as hollow rings), and the load map beside it.
  const std::string load_file = renderer ? "fig1_static_load_map.png" : out.file;
  write_png(f, dir, load_file);
  if (renderer) renderer(pictures, rows, dir / out.file);
  out.numbers = {{"file", out.file}, {"load_map_file", load_file}, {"drawn_by", renderer ? "grainpulse renderer" : "PLplot"},
                 {"columns", shown}};
  return out;
}

}  // namespace gp::figures
