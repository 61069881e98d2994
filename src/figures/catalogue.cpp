#include "figures/catalogue.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace gp::figures {

namespace {

std::vector<std::string> column_1d(int grains, double fit_from, double fit_to) {
  return {"column.dimension=1", fmt::format("column.grains={}", grains),
          fmt::format("run.until_depth={}", int(0.9 * grains)), fmt::format("analysis.fit_from={}", fit_from),
          fmt::format("analysis.fit_to={}", fit_to)};
}

std::vector<std::string> column_2d(int rows, double fit_from, double fit_to, double tolerance) {
  return {"column.dimension=2", "column.width=8", fmt::format("column.grains={}", rows),
          fmt::format("run.until_depth={}", int(0.9 * rows)), fmt::format("analysis.fit_from={}", fit_from),
          fmt::format("analysis.fit_to={}", fit_to), fmt::format("integrator.tolerance={}", tolerance)};
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Disordered columns: follow the pulse within ±16 rows (energy that voids or
// light grains trap near the surface would otherwise hold the "fastest grain"
// there), and measure c over z(1 ± 0.2): the local speed of a disordered
// column fluctuates with the local arrangement over a few grains.
const std::vector<std::string> kDisorderedAnalysis{"analysis.track_window=16", "analysis.window=0.2"};

std::vector<std::string> law(double n, double a, double v) {
  return {fmt::format("physics.n={}", n), fmt::format("physics.a={}", a), fmt::format("impulse.velocity={}", v)};
}

}  // namespace

std::string speed_run(int dim, double n, double v) { return fmt::format("{}d_n{}_v{}", dim, n, v); }
std::string shock_run(double a, double v) { return v > 0 ? fmt::format("shock_a{:g}_v{}", a, v) : fmt::format("shock_a{:g}_weak", a); }
std::string spectra_run() { return "spectra_1d_n2.5_v0.05"; }
std::string void_run(double eps) { return eps > 0 ? fmt::format("2d_voids_eps{}", eps) : "2d_defect_size_pristine"; }
std::string void_study_run(const FigureConfig& c, std::size_t column, double eps, int seed) {
  if (column == 0 && (eps == 0 || seed == 1)) return void_run(eps);
  const auto& col = c.void_columns.at(column);
  if (eps == 0) return fmt::format("2d_pristine_W{}_H{}", col.width, col.rows);
  return fmt::format("2d_voids_W{}_H{}_eps{}_seed{}", col.width, col.rows, eps, seed);
}
std::string zero_mass_run(double eps) { return fmt::format("2d_zero_mass_eps{}", eps); }
std::string ke_profile_run() { return "2d_voids_ke_profile"; }
std::string ke_profile_pristine_run() { return "2d_pristine_ke_profile"; }
std::string mass_run(int dim, double f) {
  if (f == 0 && dim == 2) return void_run(0);
  return fmt::format("{}d_mass_f{}", dim, f);
}
double speed_a(double n) { return n == 6 ? 1e8 : 1e4; }

std::vector<RunSpec> all_runs(const FigureConfig& c) {
  std::vector<RunSpec> r;
  // Figs. 3–6: weak and strong pulses, n = 5/2 and 6, 1D and 2D.
  for (double n : {2.5, 6.0}) {
    std::vector<double> v1{kWeakV}, v2{kWeakV};
    v1.insert(v1.end(), c.strong_v_1d.begin(), c.strong_v_1d.end());
    v2.insert(v2.end(), c.strong_v_2d.begin(), c.strong_v_2d.end());
    for (double v : v1)
      r.push_back({speed_run(1, n, v), plus(column_1d(c.grains_1d, c.fit_from_1d, c.fit_to_1d), law(n, speed_a(n), v))});
    for (double v : v2)
      r.push_back({speed_run(2, n, v), plus(column_2d(c.rows_2d, c.fit_from_2d, c.fit_to_2d, c.tolerance_2d),
                                            law(n, speed_a(n), v))});
  }
  // Fig. 7: shocks, n = 3, at the a that reproduces Eq. (14) and at the project's a = 1e4.
  // c over z(1 ± 0.2): a solitary wave's fastest grain jitters by ~2 % over z(1 ± 0.05) (measured at z ≈ 100–200).
  // The front must reach z·1.2 for c(z): run to 100 grains above the bottom.
  const double shock_fit_to = std::min(c.xi_fit_to, (c.grains_shock - 100) / 1.2 - 10);
  auto shock_cols = plus(column_1d(c.grains_shock, c.xi_fit_from, shock_fit_to), {"analysis.window=0.2"});
  shock_cols[2] = fmt::format("run.until_depth={}", c.grains_shock - 100);
  r.push_back({shock_run(kShockA, 0), plus(shock_cols, law(kShockN, kShockA, kWeakV)), true});
  for (double v : c.shock_v) r.push_back({shock_run(kShockA, v), plus(shock_cols, law(kShockN, kShockA, v)), true});
  r.push_back({shock_run(kShockAProject, 0), plus(shock_cols, law(kShockN, kShockAProject, kWeakV)), true});
  r.push_back({shock_run(kShockAProject, 1.0), plus(shock_cols, law(kShockN, kShockAProject, 1.0)), true});
  // Fig. 8: spectra at the paper's parameters (n = 5/2, v = 0.05); run until the pulse is 100 grains from the bottom.
  {
    std::string depths = "analysis.spectra_depths=[";
    for (std::size_t i = 0; i < c.spectra_depths.size(); ++i) depths += (i ? "," : "") + fmt::format("{}", c.spectra_depths[i]);
    depths += "]";
    auto cols = column_1d(c.grains_spectra, 30, 0.8 * c.grains_spectra);
    cols[2] = fmt::format("run.until_depth={}", c.grains_spectra - 100);
    r.push_back({spectra_run(), plus(plus(cols, law(2.5, 1e4, 0.05)), {depths})});
  }
  const auto defect_cols =
      plus(column_2d(c.rows_defects, c.fit_from_defects, c.fit_to_defects, c.tolerance_2d), law(2.5, 1e4, kWeakV));
  // Fig. 9: a void as a zero-mass defect (the grain and its contacts kept, its mass ~0), in the first
  // column; before the void runs, as its light grains' short time step makes it the dearest run of
  // the quick set. The light grains rattle fast near the surface: with the fastest-row search 16
  // rows ahead the front stays at the surface while the pulse leaves (measured, μ = 0.01); 64 rows
  // follow it. At μ = 0.001 even 64 do not (the run stops, naming the lost front): μ = 0.01.
  for (double e : c.zero_mass_fractions)
    r.push_back({zero_mass_run(e), plus(plus(defect_cols, kDisorderedAnalysis),
                                        {fmt::format("defects.mass_fraction={}", e),
                                         fmt::format("defects.mass_ratio={}", c.zero_mass_ratio), "analysis.track_window=64"})});
  // Figs. 1, 9: the void study. Each column pristine once and at its void fractions with placements
  // defects.seed = 1 … seeds (the first column's pristine run is shared with Fig. 11). Dearest
  // (tallest, widest) columns first, so that no long run starts last.
  {
    std::vector<std::size_t> order(c.void_columns.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return c.void_columns[a].rows * c.void_columns[a].width > c.void_columns[b].rows * c.void_columns[b].width;
    });
    for (std::size_t k : order) {
      const auto& col = c.void_columns[k];
      // The fastest-row search 64 rows ahead: with 16, one placement in eight (W = 8, ε = 12.5 %)
      // kept the front at the surface's rattlers while the pulse left; where 16 works, 64 gives
      // the same c(z) to the last digit (measured): ahead of the pulse the column is at rest.
      // The scene's own fit range is the defect columns' (Fig. 11 reads the first column's pristine
      // run through it); the study fits its ranges itself.
      const auto cols = plus(plus(column_2d(col.rows, c.fit_from_defects, c.fit_to_defects, c.tolerance_2d), law(2.5, 1e4, kWeakV)),
                             plus(plus({fmt::format("column.width={}", col.width)}, kDisorderedAnalysis),
                                  {"analysis.track_window=64"}));
      r.push_back({void_study_run(c, k, 0, 1), cols});
      for (double e : col.void_fractions)
        for (int seed = 1; seed <= col.seeds; ++seed)
          r.push_back({void_study_run(c, k, e, seed),
                       plus(cols, {fmt::format("defects.void_fraction={}", e), fmt::format("defects.seed={}", seed)})});
    }
  }
  // Fig. 2: kinetic energy vs depth, ε = 3.3 %, v = 0.1.
  {
    auto o = plus(column_2d(c.rows_defects, c.fit_from_defects, c.fit_to_defects, c.tolerance_2d), law(2.5, 1e4, c.fig2_v));
    o.push_back(fmt::format("defects.void_fraction={}", c.fig2_void_fraction));
    o.push_back("analysis.track_window=16");  // follow the pulse, not the energy voids scatter near the surface
    std::string t = "analysis.ke_profile_times=[";
    for (std::size_t i = 0; i < c.fig2_times.size(); ++i) t += (i ? "," : "") + fmt::format("{}", c.fig2_times[i]);
    r.push_back({ke_profile_run(), plus(o, {t + "]"})});
    // The same kick into the pristine column, for comparison.
    o.erase(std::remove_if(o.begin(), o.end(), [](const std::string& x) { return x.rfind("defects.", 0) == 0; }), o.end());
    r.push_back({ke_profile_pristine_run(), plus(o, {t + "]"})});
  }
  // Figs. 10, 11: bimodal mass defects in 2D (relaxed) and 1D (exact).
  for (double f : c.mass_fractions) {
    auto mass = std::vector<std::string>{fmt::format("defects.mass_fraction={}", f), fmt::format("defects.mass_ratio={}", c.mass_ratio)};
    if (f == 0) mass.clear();
    const double fit_to = std::min(c.fit_to_1d, 0.9 * c.grains_1d / 1.2 - 10);  // c(z) needs the front at 1.2 z
    auto one_d = plus(plus(column_1d(c.grains_1d, c.fit_from_1d, fit_to), law(2.5, 1e4, kWeakV)), kDisorderedAnalysis);
    r.push_back({mass_run(1, f), plus(one_d, mass)});
    if (f > 0) r.push_back({mass_run(2, f), plus(plus(defect_cols, kDisorderedAnalysis), mass)});
  }
  return r;
}

}  // namespace gp::figures
