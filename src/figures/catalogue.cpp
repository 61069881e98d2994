#include "figures/catalogue.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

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

// W = B = width (the fcc stacking, the default), grains = layers.
std::vector<std::string> column_3d(int width, int layers, double fit_from, double fit_to) {
  return {"column.dimension=3", fmt::format("column.width={}", width), fmt::format("column.breadth={}", width),
          fmt::format("column.grains={}", layers), fmt::format("run.until_depth={}", int(0.9 * layers)),
          fmt::format("analysis.fit_from={}", fit_from), fmt::format("analysis.fit_to={}", fit_to)};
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
std::string void_3d_run(double eps, int seed) {
  return eps > 0 ? fmt::format("3d_voids_eps{}_seed{}", eps, seed) : "3d_voids_pristine";
}
std::string shock_run(int dim, double n, double a, double v) {
  return v > 0 ? fmt::format("shock_{}d_n{}_a{:g}_v{}", dim, n, a, v) : fmt::format("shock_{}d_n{}_a{:g}_weak", dim, n, a);
}
double shock_a(double n) { return std::pow(kShockA, n / kShockN); }
std::string spectra_run(int dim) { return fmt::format("spectra_{}d_n2.5_v0.05", dim); }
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
std::string mass_run(int dim, double f, double ratio) {
  if (f == 0 && dim == 2) return void_run(0);
  if (f == 0 || ratio == 2.0) return fmt::format("{}d_mass_f{}", dim, f);
  return fmt::format("{}d_mass_mu{}_f{}", dim, ratio, f);
}
std::string speed_noise_run(double n, double amplitude, int rows, const FigureConfig& c) {
  const std::string base = amplitude > 0 ? fmt::format("{}_noise{:g}", speed_run(2, n, kWeakV), amplitude) : speed_run(2, n, kWeakV);
  return rows == c.rows_2d ? base : fmt::format("{}_h{}", base, rows);
}
std::string void_noise_run(double eps, double amplitude) { return fmt::format("{}_noise{:g}", void_run(eps), amplitude); }
double speed_a(double n) {
  if (n == 6) return 1e8;
  if (n == 10) return 1e13;
  return 1e4;
}

std::vector<RunSpec> all_runs(const FigureConfig& c) {
  std::vector<RunSpec> r;
  // Figs. 3–6 and the slopes for other n: weak pulses (the 2D ones in the 8000-row column cost
  // ~20 s each on an idle core, the 1D ones 2–7 s).
  std::vector<double> weak_n{2.5, 6.0};
  weak_n.insert(weak_n.end(), c.extra_slope_n.begin(), c.extra_slope_n.end());
  for (double n : weak_n)
    r.push_back({speed_run(2, n, kWeakV), plus(column_2d(c.rows_2d, c.fit_from_2d, c.fit_to_2d, c.tolerance_2d),
                                               law(n, speed_a(n), kWeakV))});
  // Figs. 5, 6 with sideways noise: the tall column to noise_until_depth, and a shorter one to 90 %.
  // analysis.energy_every = 0.05: the symmetry-break time to within 0.05 time units.
  // The shorter column also runs without noise: the front is sampled every 0.2 rows at the deepest
  // row's c0, so columns of different heights sample it differently, which moves c(z) by ~2e-4 and
  // the sampled amplitude by ~1e-3 (measured): each noisy run is compared with the same column.
  std::vector<double> amplitudes{0.0};
  amplitudes.insert(amplitudes.end(), c.noise_amplitudes.begin(), c.noise_amplitudes.end());
  for (double n : {2.5, 6.0})
    for (double amp : amplitudes)
      for (int rows : {c.rows_2d, c.noise_rows_short}) {
        if (amp == 0 && rows == c.rows_2d) continue;  // the weak run above
        auto o = plus(column_2d(rows, c.fit_from_2d, std::min(c.fit_to_2d, 0.8 * rows), c.tolerance_2d), law(n, speed_a(n), kWeakV));
        if (rows == c.rows_2d) o[3] = fmt::format("run.until_depth={}", c.noise_until_depth);
        if (amp > 0) o = plus(o, {fmt::format("impulse.sideways_noise={:g}", amp), "run.energy_every=0.05"});
        r.push_back({speed_noise_run(n, amp, rows, c), o});
      }
  for (double n : weak_n)
    r.push_back({speed_run(1, n, kWeakV), plus(column_1d(c.grains_1d, c.fit_from_1d, c.fit_to_1d), law(n, speed_a(n), kWeakV))});
  // Figs. 3–6: strong pulses, n = 5/2 and 6 (2D: in the shorter column, see config.hpp).
  for (double n : {2.5, 6.0}) {
    for (double v : c.strong_v_1d)
      r.push_back({speed_run(1, n, v), plus(column_1d(c.grains_1d, c.fit_from_1d, c.fit_to_1d), law(n, speed_a(n), v))});
    for (double v : c.strong_v_2d)
      r.push_back({speed_run(2, n, v),
                   plus(column_2d(c.rows_2d_strong, c.fit_from_2d, std::min(c.fit_to_2d, 0.8 * c.rows_2d_strong), c.tolerance_2d),
                        law(n, speed_a(n), v))});
  }
  // Figs. 7, 7b–d: shocks. Every law n at a^(1/n) = (3.6e5)^(1/3) (shock_a), each kick v and its weak
  // reference, 1D and 2D; and n = 3 at the project's a = 1e4 (the a-sensitivity of Fig. 7).
  // c over z(1 ± 0.2): a solitary wave's fastest grain jitters by ~2 % over z(1 ± 0.05) (measured at z ≈ 100–200).
  // The front must reach z·1.2 for c(z): run to 100 grains (rows) above the bottom.
  auto shock_cols = [&](int dim) {
    const int rows = dim == 1 ? c.grains_shock : c.rows_shock_2d;
    const double to = std::min(dim == 1 ? c.xi_fit_to : c.xi_fit_to_2d, (rows - 100) / 1.2 - 10);
    auto cols = dim == 1 ? column_1d(rows, c.xi_fit_from, to) : column_2d(rows, c.xi_fit_from, to, c.tolerance_2d);
    cols[dim == 1 ? 2 : 3] = fmt::format("run.until_depth={}", rows - 100);
    return plus(cols, {"analysis.window=0.2"});
  };
  for (int dim : {1, 2})
    for (double n : c.shock_n) {
      const double a = shock_a(n);
      r.push_back({shock_run(dim, n, a, 0), plus(shock_cols(dim), law(n, a, kWeakV)), true});
      for (double v : c.shock_v) r.push_back({shock_run(dim, n, a, v), plus(shock_cols(dim), law(n, a, v)), true});
    }
  r.push_back({shock_run(1, kShockN, kShockAProject, 0), plus(shock_cols(1), law(kShockN, kShockAProject, kWeakV)), true});
  r.push_back({shock_run(1, kShockN, kShockAProject, 1.0), plus(shock_cols(1), law(kShockN, kShockAProject, 1.0)), true});
  // Figs. 8, 8b: spectra at the paper's parameters (n = 5/2, v = 0.05), 1D and 2D (W = 8: the grain in
  // column 0 of each recorded row); run until the pulse is 100 grains (rows) from the bottom.
  {
    const std::string depths = fmt::format("analysis.spectra_depths=[{}]", fmt::join(c.spectra_depths, ","));
    auto cols = column_1d(c.grains_spectra, 30, 0.8 * c.grains_spectra);
    cols[2] = fmt::format("run.until_depth={}", c.grains_spectra - 100);
    r.push_back({spectra_run(1), plus(plus(cols, law(2.5, 1e4, 0.05)), {depths})});
    auto cols2 = column_2d(c.grains_spectra, 30, 0.8 * c.grains_spectra, c.tolerance_2d);
    cols2[3] = fmt::format("run.until_depth={}", c.grains_spectra - 100);
    r.push_back({spectra_run(2), plus(plus(cols2, law(2.5, 1e4, 0.05)), {depths})});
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
  // Fig. 9 with sideways noise. analysis.track_window = 256 (the default), not 16: the leading edge
  // searches only track_window rows ahead of itself, and its noise floor is measured 32–160 rows
  // ahead, so with 16 it never measures one and 1e-6 noise (row speeds ~1e-5 at once) reads as the
  // pulse's edge running away (the run stops at t = 0.03). The fastest row is still searched only
  // 16 rows behind the last one and never ahead of the edge; without noise 16 and 256 give the same
  // c(z) to every printed digit (measured at ε = 0.05).
  for (double e : c.noise_void_fractions)
    for (double amp : c.noise_amplitudes) {
      auto o = defect_cols;
      if (e > 0) o.push_back(fmt::format("defects.void_fraction={}", e));
      r.push_back({void_noise_run(e, amp), plus(o, {"analysis.track_window=256", "analysis.window=0.2",
                                                    fmt::format("impulse.sideways_noise={:g}", amp)})});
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
  // Figs. 10, 11 and the mass-ratio study: bimodal mass defects in 2D (relaxed) and 1D (exact), for
  // every ratio μ (the pristine column, f = 0, is shared by all ratios).
  const double mass_fit_to = std::min(c.fit_to_1d, 0.9 * c.grains_1d / 1.2 - 10);  // c(z) needs the front at 1.2 z
  const auto one_d = plus(plus(column_1d(c.grains_1d, c.fit_from_1d, mass_fit_to), law(2.5, 1e4, kWeakV)), kDisorderedAnalysis);
  r.push_back({mass_run(1, 0), one_d});
  for (double mu : c.mass_ratios)
    for (double f : c.mass_fractions) {
      if (f == 0) continue;
      const std::vector<std::string> mass{fmt::format("defects.mass_fraction={}", f), fmt::format("defects.mass_ratio={}", mu)};
      r.push_back({mass_run(1, f, mu), plus(one_d, mass)});
      r.push_back({mass_run(2, f, mu), plus(plus(defect_cols, kDisorderedAnalysis), mass)});
    }
  // The 3D figure: weak pulses for n = 5/2 and 6 in a pristine 4 × 4 column, and voids in the
  // wider one (followed as the 2D void columns are: the fastest layer searched 64 layers ahead).
  for (double n : {2.5, 6.0})
    r.push_back({speed_run(3, n, kWeakV), plus(column_3d(4, c.layers_3d, c.fit_from_3d, c.fit_to_3d), law(n, speed_a(n), kWeakV))});
  {
    const auto cols = plus(plus(column_3d(c.width_3d_voids, c.layers_3d_voids, c.fit_from_3d_voids, c.fit_to_3d_voids),
                                law(2.5, 1e4, kWeakV)),
                           plus(kDisorderedAnalysis, {"analysis.track_window=64"}));
    r.push_back({void_3d_run(0, 1), cols});
    for (double e : c.void_fractions_3d)
      for (int seed = 1; seed <= c.seeds_3d; ++seed)
        r.push_back({void_3d_run(e, seed), plus(cols, {fmt::format("defects.void_fraction={}", e), fmt::format("defects.seed={}", seed)})});
  }
  return r;
}

}  // namespace gp::figures
