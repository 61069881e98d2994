#include "figures/config.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace gp::figures {

namespace {

// Fig. 9's void study. Full set: every void fraction on the paper's column (W = 8, 1000 rows); the
// width (16) at 5 % and 10 % and the depth (4000 rows) at 10 %, 8 placements everywhere: ~420
// CPU-seconds, ~3.5 minutes on two idle threads (measured at load 6: its 75 runs took 1170 of the
// set's 1315 run-seconds, the whole set 471 CPU-s; a 4000-row run ~30 CPU-s, the zero-mass run ~17,
// a 1000-row run 3–7). Not 12.5 % there: 1 of 8 placements (W = 16)
// and 3 of 8 (4000 rows) do not hold their voids through the relaxation (a void closes at
// t ≈ 3–5), while every 10 % placement does (measured). Fit ranges, read from the same runs: the
// paper's z = 30–740 (the pristine slope there is 0.163, not yet 1/6) and one from z = 100, past
// the shallow rows where a v = 0.01 kick is not yet weak (to 3000 on the deep column).
// Quick: two placements of the quick column, one of a 16-wide one, fits from z = 30 and 60: from
// z = 20 the fastest row of a disordered column now and then steps back at the shallowest depths
// (c < 0 at z = 20: W = 8, ε = 12.5 %, seed 5, measured), which takes the placement out of k.
std::vector<FigureConfig::VoidColumn> void_study(const FigureConfig& c) {
  std::vector<double> eps;
  for (double e : c.void_fractions)
    if (e > 0) eps.push_back(e);
  const std::pair<double, double> paper{std::max(30.0, c.fit_from_defects), c.fit_to_defects};
  if (c.quick) return {{8, c.rows_defects, eps, 2, {paper, {60, c.fit_to_defects}}},
                       {16, c.rows_defects, {0.10}, 1, {paper, {60, c.fit_to_defects}}}};
  return {{8, c.rows_defects, eps, 8, {paper, {100, c.fit_to_defects}}},
          {16, c.rows_defects, {0.05, 0.10}, 8, {paper, {100, c.fit_to_defects}}},
          {8, 4000, {0.10}, 8, {paper, {100, 3000}}}};
}

}  // namespace

FigureConfig make_config(bool quick) {
  FigureConfig c;
  c.quick = quick;
  if (!quick) {
    c.void_columns = void_study(c);
    return c;
  }
  // Weak-pulse slopes: fits from z = 100, as in the full set. Shallower than that a v = 0.01 kick is
  // not yet weak (c/c0 − 1 = +1 … +3 % at z = 20–30, falling with depth), which pulled the quick slopes
  // 0.001 (1D, n = 5/2) to 0.009 (2D, n = 5/2) below the prediction when the fits began at z = 20–30.
  // 600 rows give the 2D fit z = 100–440 (0.5 s per weak run).
  c.grains_1d = 2000;
  c.fit_from_1d = 100, c.fit_to_1d = 1500;
  c.rows_2d = 600;
  c.fit_from_2d = 100, c.fit_to_2d = 440;
  c.rows_2d_strong = 600;
  c.strong_v_2d = {0.5};
  c.noise_until_depth = 400;
  c.noise_void_fractions = {0.0, 0.125};
  c.noise_rows_short = 300;
  c.rows_defects = 300;
  c.fit_from_defects = 20, c.fit_to_defects = 220;
  c.mass_fractions = {0.0, 0.25, 0.5};
  c.fig2_times = {1, 2, 4};
  c.grains_shock = 3000, c.rows_shock_2d = 600;
  c.xi_fit_from = 30, c.xi_fit_to = 2400, c.xi_fit_to_2d = 400;
  c.grains_spectra = 1800;
  c.layers_3d = 400, c.fit_from_3d = 100, c.fit_to_3d = 300;
  c.layers_3d_voids = 150, c.fit_from_3d_voids = 20, c.fit_to_3d_voids = 110;  // a 3D void run relaxes for ~40 time units
  c.void_fractions_3d = {0.05, 0.125};
  c.seeds_3d = 1;
  c.void_columns = void_study(c);
  return c;
}

std::string num_label(double x) { return fmt::format("{:g}", x); }

}  // namespace gp::figures
