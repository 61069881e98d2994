#include "figures/config.hpp"

#include <fmt/format.h>

namespace gp::figures {

FigureConfig make_config(bool quick) {
  FigureConfig c;
  c.quick = quick;
  if (!quick) return c;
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
  return c;
}

std::string num_label(double x) { return fmt::format("{:g}", x); }

}  // namespace gp::figures
