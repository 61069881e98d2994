// Figs. 5, 6 and 9 with sideways noise (issue 19, deliverable 3): the pristine 2D lattice stays
// exactly symmetric (in-row neighbours touch with zero force, nothing pushes a grain sideways), so
// the figures' columns never show what a real column, never exactly symmetric, does. Here every free
// grain starts displaced sideways by a uniform random amount in [−x, x] (impulse.sideways_noise,
// x = 1e-12 and 1e-6 grain diameters), beside the exact symmetric run of the same column: when the
// symmetry breaks, how much sideways motion grows, and what it does to the pulse — its speed c(z),
// the slope, its amplitude (the fastest row's speed) and its lead (how far the leading edge runs
// ahead of the fastest row, a measure of the pulse's front width).
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

namespace {

// Mean fastest-row speed and lead (edge − fastest row) over the samples with the front in z(1 ± 0.05):
// the fastest row hops between the pulse's lobes, so a single sample would jitter.
struct PulseShape {
  double amplitude = NAN, lead = NAN;
};
PulseShape pulse_shape_at(const Simulation& s, double z) {
  double a = 0, l = 0;
  int n = 0;
  for (const auto& f : s.front_track())
    if (f.depth >= 0.95 * z && f.depth <= 1.05 * z) a += f.speed, l += f.edge - f.depth, ++n;
  return n ? PulseShape{a / n, l / n} : PulseShape{};
}

double front_depth_at_time(const Simulation& s, double t) {
  double best = NAN, dt = INFINITY;
  for (const auto& f : s.front_track())
    if (std::fabs(f.time - t) < dt) dt = std::fabs(f.time - t), best = f.depth;
  return best;
}

// First energy sample with sideways kinetic energy ≥ level × injected energy (NaN: never).
double first_time_sideways_above(const Simulation& s, double level) {
  for (const auto& e : s.energies())
    if (e.sideways_kinetic >= level * s.injected_energy()) return e.time;
  return NAN;
}

// Log–log slope of c(z) of a run over [from, to], at depths spaced 16 per decade from `from` (the
// same depths for any two runs: a run's own speed profile is spaced over the range it travelled,
// and two short fits on different depths differ by ~1e-3 in slope).
PowerLawFit slope_over(const Simulation& s, double from, double to) {
  std::vector<double> z, c;
  for (double zz : log_spaced_depths(from, to, 16)) {
    const double cz = s.speed_at(zz).c;
    if (std::isfinite(cz)) z.push_back(zz), c.push_back(cz);
  }
  return z.size() >= 3 ? fit_power_law(z, c) : PowerLawFit{NAN, NAN};
}

std::string short_error(const std::string& e) { return e.size() > 90 ? e.substr(0, 87) + "…" : e; }

std::string amp_label(double a) { return fmt::format("{:g}", a); }

}  // namespace

FigureResult figure_noise_2d(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "noise_2d";
  out.file = "noise_2d_figs5_6_sideways.png";
  plot::Panel a, b, c;
  a.vx0 = 0.07, a.vx1 = 0.32, b.vx0 = 0.41, b.vx1 = 0.66, c.vx0 = 0.74, c.vx1 = 0.98;
  a.vy0 = b.vy0 = c.vy0 = 0.34, a.vy1 = b.vy1 = c.vy1 = 0.91;
  b.logx = c.logx = true;
  a.xlabel = "time t (τ)";
  a.ylabel = "log#d10#u(sideways KE / pulse energy)";
  a.title = "(a) sideways motion, n = 5/2";
  b.xlabel = c.xlabel = "depth z (rows)";
  b.title = "(b) pulse speed c(z)";
  c.title = "(c) pulse amplitude";
  a.legend_at = plot::Panel::Corner::BottomRight;
  b.legend_at = c.legend_at = plot::Panel::Corner::TopLeft;
  b.room_top = c.room_top = 0.8;
  a.text_scale = b.text_scale = c.text_scale = 0.85;
  json list = json::array();
  std::vector<std::string> stopped;
  int k = 0;
  for (double n : {2.5, 6.0}) {
    for (double amp : cfg.noise_amplitudes)
      for (int rows : {cfg.rows_2d, cfg.noise_rows_short}) {
        const auto& sym_name = speed_noise_run(n, 0, rows, cfg);  // the same column without noise
        if (!runs.ok(sym_name)) continue;
        const Simulation& sym = runs.sim(sym_name);
        const auto& name = speed_noise_run(n, amp, rows, cfg);
        json j = {{"run", name}, {"n", n}, {"amplitude", amp}, {"rows", rows}, {"symmetric_run", sym_name}};
        if (!runs.ok(name)) {
          j["status"] = "stopped";
          j["error"] = runs.at(name).error;
          // Measured (n = 6, 8000 rows): at integrator.tolerance 1e-3 as at 1e-2 the same stop, with the
          // column's sideways kinetic energy at 5e4 times the pulse's by t = 2 and the integration error
          // 6e-5 of it: the guard, which measures the error against the pulse's energy, marks the buckling.
          if (runs.at(name).error.find("energy error") != std::string::npos)
            j["reading"] = "the buckled column's own motion outweighs the pulse's energy many times over; the energy guard "
                           "(error against the pulse's energy) stops the run — lowering dt does not help";
          stopped.push_back(fmt::format("n = {:g}, x = {}, {} rows: {}", n, amp_label(amp), rows, short_error(runs.at(name).error)));
          list.push_back(j);
          continue;
        }
        const Simulation& s = runs.sim(name);
        const auto st = s.stats();
        const double E = s.injected_energy();
        const auto& en = s.energies();
        json crossings = json::array();
        for (double level : {1e-3, 1e-2, 1.0}) {
          const double t = first_time_sideways_above(s, level);
          crossings.push_back({{"sideways_over_pulse_energy", level}, {"time", num(t)},
                               {"front_depth", num(std::isfinite(t) ? front_depth_at_time(s, t) : NAN)}});
        }
        const double side_end = en.empty() ? NAN : en.back().sideways_kinetic / E;
        const double side_share_end = en.empty() || !(en.back().kinetic > 0) ? NAN : en.back().sideways_kinetic / en.back().kinetic;
        // The pulse: speed, amplitude and lead against the symmetric run at the same depths.
        json at = json::array();
        const double reach = 0.8 * s.front_depth();
        for (double zz : {100.0, 300.0, 1000.0, 1400.0})
          if (zz < reach) {
            const auto pn = s.speed_at(zz), ps = sym.speed_at(zz);
            const auto shn = pulse_shape_at(s, zz), shs = pulse_shape_at(sym, zz);
            at.push_back({{"z", zz}, {"c", num(pn.c)}, {"c_symmetric", num(ps.c)}, {"c_rel_change", num(pn.c / ps.c - 1)},
                          {"amplitude", num(shn.amplitude)}, {"amplitude_symmetric", num(shs.amplitude)},
                          {"amplitude_rel_change", num(shn.amplitude / shs.amplitude - 1)},
                          {"lead", num(shn.lead)}, {"lead_symmetric", num(shs.lead)}});
          }
        const double from = s.scene().analysis.fit_from, to = std::min(s.fit().to, reach);
        const auto fn = slope_over(s, from, to), fs = slope_over(sym, from, to);  // on the same depths
        j.update({{"status", "completed"},
                  {"symmetry_broken_time", st.symmetry_broken_time},
                  {"symmetry_broken_definition", "first energy sample (every 0.05 τ) with sideways kinetic energy > 1e-3 of the pulse's"},
                  {"front_depth_at_symmetry_break", num(st.symmetry_broken_time >= 0 ? front_depth_at_time(s, st.symmetry_broken_time) : NAN)},
                  {"sideways_ke_max_over_pulse_energy", st.sideways_ke_max / E},
                  {"sideways_ke_end_over_pulse_energy", num(side_end)},
                  {"sideways_share_of_kinetic_energy_end", num(side_share_end)},
                  {"crossings", crossings},
                  {"end_time", s.state().time},
                  {"front_depth_end", s.front_depth()},
                  {"energy_drift", st.energy_drift_max},
                  {"slope", {{"range", {from, to}}, {"noisy", num(fn.slope)}, {"noisy_err", num(fn.slope_err)},
                             {"symmetric", num(fs.slope)}, {"symmetric_err", num(fs.slope_err)},
                             {"change", num(fn.slope - fs.slope)}}},
                  {"at_depths", at}});
        list.push_back(j);
        // Draw the n = 5/2 runs (the n = 6 noisy columns do not carry a pulse: see the notes).
        if (n != 2.5) continue;
        const auto colour = plot::nth_colour(k);
        const std::string label = fmt::format("x = {}, {} rows", amp_label(amp), rows);
        plot::Series side;
        side.colour = colour;
        side.label = label;
        side.line_style = rows == cfg.rows_2d ? 1 : 2;
        for (const auto& e : en)
          if (e.sideways_kinetic > 0) side.x.push_back(e.time), side.y.push_back(std::log10(e.sideways_kinetic / E));
        a.series.push_back(side);
        plot::Series dc, da;
        dc.style = da.style = plot::Style::Markers;
        dc.colour = da.colour = colour;
        dc.marker = da.marker = marker(k);
        dc.label = da.label = label;
        for (double zz : log_spaced_depths(from, reach, 8)) {
          dc.x.push_back(zz), dc.y.push_back(s.speed_at(zz).c / sym.speed_at(zz).c - 1);
          da.x.push_back(zz), da.y.push_back(pulse_shape_at(s, zz).amplitude / pulse_shape_at(sym, zz).amplitude - 1);
        }
        b.series.push_back(dc), c.series.push_back(da);
        ++k;
      }
  }
  // The symmetric run's line in (a) would be at 0 (exactly: nothing moves sideways); say so instead.
  const double pulse_energy = runs.ok(speed_run(2, 2.5, kWeakV)) ? runs.sim(speed_run(2, 2.5, kWeakV)).injected_energy() : NAN;
  a.notes = {"symmetric runs: sideways KE exactly 0", fmt::format("pulse energy ½ W m v#u2#d = {:.3g}", pulse_energy)};
  a.notes_at = plot::Panel::Corner::TopLeft;
  a.room_top = 0.35;
  scale_to_decade(b, "c#dnoisy#u / c#dsymmetric#u − 1");
  scale_to_decade(c, "a#dnoisy#u / a#dsymmetric#u − 1");
  c.notes = {"a: the fastest row's speed"};
  c.notes_at = plot::Panel::Corner::BottomRight;
  plot::Figure f;
  f.width = 1600, f.height = 860;
  f.panels = {a, b, c};
  std::string cap = fmt::format("Figs. 5, 6 with sideways noise: every free grain displaced sideways by a uniform random x·[−1, 1] r#dc#u at t = 0, "
                                "weak kick v = {:g}, W = 8;\ncompared with the exactly symmetric run of the same column (solid: {} rows, dashed: {} rows); τ: the model's time unit",
                                kWeakV, cfg.rows_2d, cfg.noise_rows_short);
  for (const auto& s : stopped) cap += "\nstopped (figures.json: why): " + s;
  f.caption = cap;
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file},
                 {"runs", list},
                 {"noise", "impulse.sideways_noise = x: uniform random sideways displacement in [−x, x] r_c of every free grain at t = 0"},
                 {"pulse_shape", "amplitude = mean fastest-row speed, lead = mean (leading edge − fastest row) in rows, over samples "
                                 "with the front in z(1 ± 0.05). With noise the leading edge's threshold rises with the column's own "
                                 "motion (10 × the median row speed ahead of it), so a shorter lead says where the pulse rises above "
                                 "that motion, not that the pulse changed: its amplitude and speed do not"}};
  return out;
}

FigureResult figure_voids_noise(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig9_noise";
  out.file = "voids_sideways_noise.png";
  plot::Panel a, b;
  a.vx0 = 0.11, a.vx1 = 0.53, b.vx0 = 0.63, b.vx1 = 0.97;
  a.vy0 = b.vy0 = 0.21, a.vy1 = b.vy1 = 0.88;
  a.logx = true;
  a.xlabel = "depth z (rows)";
  a.title = "(a) Fig. 9's columns with sideways noise: c(z)";
  b.xlabel = "1 − ε";
  b.ylabel = "A / A#d0#u  (exponent held at 1/6)";
  b.title = "(b) prefactor";
  a.legend_at = plot::Panel::Corner::TopLeft;
  a.room_top = 0.8;
  b.legend_at = plot::Panel::Corner::BottomRight;
  json list = json::array(), fits = json::object();
  // The prefactor of c = A z^(1/6) over the column's fit range, as Fig. 9 measures it.
  auto prefactor = [](const Simulation& s) {
    std::vector<double> z, c;
    profile_in_range(s, s.scene().analysis.fit_from, s.scene().analysis.fit_to, z, c);
    return prefactor_at_fixed_exponent(z, c, 1.0 / 6.0);
  };
  auto void_fraction = [](const Simulation& s) { return s.defects().voids > 0 ? s.defects().void_fraction : 0.0; };
  // Without noise: Fig. 9's own runs, every ε.
  {
    std::vector<double> x, y;
    double A0 = NAN;
    for (double e : cfg.void_fractions)
      if (runs.ok(void_run(e))) {
        const Simulation& s = runs.sim(void_run(e));
        if (e == 0) A0 = prefactor(s).A;
        x.push_back(1 - void_fraction(s)), y.push_back(prefactor(s).A);
      }
    for (auto& v : y) v /= A0;
    plot::Series pts;
    pts.style = plot::Style::Markers;
    pts.colour = plot::Blue;
    pts.marker = marker(0);
    pts.label = "no noise (Fig. 9)";
    pts.x = x, pts.y = y;
    b.series.push_back(pts);
    // k over the noisy runs' ε only, for a like-for-like comparison.
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (double e : cfg.noise_void_fractions)
        if (std::fabs((1 - x[i]) - e) < 0.005) xs.push_back(x[i]), ys.push_back(y[i]);
    const auto lf = linear_fit(xs, ys), lf_all = linear_fit(x, y);
    fits["no_noise"] = {{"k", num(lf.slope)}, {"intercept", num(lf.intercept)}, {"points", lf.points},
                        {"k_all_eps", num(lf_all.slope)}, {"A0", num(A0)}};
  }
  int k = 1;
  for (double amp : cfg.noise_amplitudes) {
    std::vector<double> x, y;
    double A0 = NAN;
    for (double e : cfg.noise_void_fractions) {
      const auto& name = void_noise_run(e, amp);
      json j = {{"run", name}, {"eps_nominal", e}, {"amplitude", amp}, {"reference", void_run(e)}};
      if (!runs.ok(name) || !runs.ok(void_run(e))) {
        j["error"] = runs.ok(name) ? runs.at(void_run(e)).error : runs.at(name).error;
        list.push_back(j);
        continue;
      }
      const Simulation& s = runs.sim(name);
      const Simulation& ref = runs.sim(void_run(e));
      const auto P = prefactor(s), Pr = prefactor(ref);
      if (e == 0) A0 = P.A;
      x.push_back(1 - void_fraction(s)), y.push_back(P.A);
      const auto& an = s.scene().analysis;
      plot::Series dc;
      dc.style = plot::Style::Markers;
      dc.colour = plot::nth_colour(k);
      dc.marker = marker(e == 0 ? 0 : (e < 0.1 ? 1 : 2));
      dc.label = fmt::format("x = {}, ε = {:.1f} %", amp_label(amp), 100 * void_fraction(s));
      double worst = 0, sum2 = 0;
      int m = 0;
      for (double zz : log_spaced_depths(an.fit_from, an.fit_to, 16)) {
        const double r = s.speed_at(zz).c / ref.speed_at(zz).c - 1;
        if (!std::isfinite(r)) continue;
        dc.x.push_back(zz), dc.y.push_back(r);
        worst = std::max(worst, std::fabs(r)), sum2 += r * r, ++m;
      }
      a.series.push_back(dc);
      j.update({{"eps", void_fraction(s)},
                {"c_rel_change_max", worst}, {"c_rel_change_rms", m ? std::sqrt(sum2 / m) : NAN}, {"depths", m},
                {"A", P.A}, {"A_no_noise", Pr.A}, {"A_rel_change", P.A / Pr.A - 1},
                {"slope", s.fit().slope}, {"slope_no_noise", ref.fit().slope},
                {"sideways_ke_max_over_pulse_energy", s.stats().sideways_ke_max / s.injected_energy()},
                {"sideways_ke_max_over_pulse_energy_no_noise", ref.stats().sideways_ke_max / ref.injected_energy()},
                {"symmetry_broken_time", s.stats().symmetry_broken_time},
                {"symmetry_broken_time_no_noise", ref.stats().symmetry_broken_time}});
      list.push_back(j);
    }
    for (auto& v : y) v /= A0;
    plot::Series pts;
    pts.style = plot::Style::Markers;
    pts.colour = plot::nth_colour(k);
    pts.marker = marker(k + 4);
    pts.marker_scale = k == 1 ? 1.5 : 1.0;  // the open circle around the open square: the sets coincide
    pts.label = fmt::format("sideways noise x = {}", amp_label(amp));
    pts.x = x, pts.y = y;
    b.series.push_back(pts);
    const auto lf = linear_fit(x, y);
    fits[fmt::format("noise_{}", amp_label(amp))] = {{"k", num(lf.slope)}, {"intercept", num(lf.intercept)}, {"points", lf.points}, {"A0", num(A0)}};
    ++k;
  }
  b.xmin = 0.86, b.xmax = 1.005, b.ymin = 0.70, b.ymax = 1.03;
  scale_to_decade(a, "c / c#dno noise#u − 1");
  plot::Figure f;
  f.width = 1400, f.height = 720;
  f.panels = {a, b};
  f.caption = fmt::format("Fig. 9's 2D columns (W = 8, {} rows, relaxed) with every free grain displaced sideways by x·[−1, 1] r#dc#u at t = 0;\n"
                          "noise-free runs are Fig. 9's; A/A0 = 1 − kε fitted over ε = {}",
                          cfg.rows_defects, [&] {
                            std::string s;
                            for (double e : cfg.noise_void_fractions) s += (s.empty() ? "" : ", ") + fmt::format("{:g} %", 100 * e);
                            return s;
                          }());
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file}, {"runs", list}, {"prefactor_fits", fits},
                 {"k_definition", "A/A0 = intercept + k (1 − ε), fitted over the noisy runs' ε (no_noise: the same ε of Fig. 9)"}};
  return out;
}

}  // namespace gp::figures
