// Sizes of the figure runs: the full set (the paper's columns, ~10 minutes on
// two cores) and --quick (small columns, for tests, well under two minutes).
#pragma once

#include <string>
#include <vector>

namespace gp::figures {

struct FigureConfig {
  bool quick = false;
  // 1D pristine (Figs. 3, 4) and 1D mass defects (Fig. 11b).
  int grains_1d = 10000;
  double fit_from_1d = 100, fit_to_1d = 8000;
  std::vector<double> strong_v_1d{0.1, 0.5};
  // 2D pristine (Figs. 5, 6): W = 8, H rows.
  int rows_2d = 2000;
  double fit_from_2d = 100, fit_to_2d = 1500;
  std::vector<double> strong_v_2d{0.1, 0.5};
  // 2D columns with voids / mass defects (Figs. 1, 2, 9, 10, 11).
  int rows_defects = 1000;
  double fit_from_defects = 30, fit_to_defects = 740;  // c(z) over z(1 ± 0.2) needs the front at 1.2 z ≤ 0.9 H
  std::vector<double> void_fractions{0.0, 0.025, 0.05, 0.075, 0.10, 0.125};
  std::vector<double> mass_fractions{0.0, 0.1, 0.3, 0.5};
  double mass_ratio = 2.0;
  double fig2_void_fraction = 0.033, fig2_v = 0.1;
  std::vector<double> fig2_times{2, 5, 10, 15};
  // Shocks (Figs. 7, 7b–d): laws n at a = shock_a(n) (n = 3: 3.6e5, Π ≈ 6e5 at v = 1, the value that
  // reproduces Eq. 14), kicks v; 1D chains of grains_shock grains, 2D W = 8 columns of rows_shock_2d rows.
  int grains_shock = 12600, rows_shock_2d = 2000;
  double xi_fit_from = 100, xi_fit_to = 10000, xi_fit_to_2d = 1500;
  std::vector<double> shock_n{2.5, 3.0, 6.0, 10.0};
  std::vector<double> shock_v{0.1, 0.3, 1.0};
  // Spectra (Figs. 8, 8b): n = 5/2, v = 0.05, 1D and 2D (W = 8) columns of grains_spectra grains (rows).
  int grains_spectra = 2500;
  std::vector<double> spectra_depths{100, 200, 400, 800, 1600};
  // 2D runs use integrator.tolerance = 1e-2 (dt ≈ 3× the default; c changes by ≤ 0.1 %, measured).
  double tolerance_2d = 1e-2;
  int jobs = 2;
};

FigureConfig make_config(bool quick);

// "0.01" → "0.01": compact number for run names and labels.
std::string num_label(double x);

}  // namespace gp::figures
