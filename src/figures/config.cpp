#include "figures/config.hpp"

#include <fmt/format.h>

namespace gp::figures {

FigureConfig make_config(bool quick) {
  FigureConfig c;
  c.quick = quick;
  if (!quick) return c;
  c.grains_1d = 2000;
  c.fit_from_1d = 30, c.fit_to_1d = 1500;
  c.rows_2d = 300;
  c.fit_from_2d = 20, c.fit_to_2d = 220;
  c.strong_v_2d = {0.5};
  c.rows_defects = 300;
  c.fit_from_defects = 20, c.fit_to_defects = 220;
  c.mass_fractions = {0.0, 0.25, 0.5};
  c.fig2_times = {1, 2, 4};
  c.grains_shock = 3000;
  c.xi_fit_from = 30, c.xi_fit_to = 2400;
  c.shock_v = {0.3, 1.0};
  c.grains_spectra = 1800;
  return c;
}

std::string num_label(double x) { return fmt::format("{:g}", x); }

}  // namespace gp::figures
