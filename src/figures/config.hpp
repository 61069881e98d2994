// Sizes of the figure runs: the full set (the paper's columns, ~10 minutes on
// two cores) and --quick (small columns, for tests, well under two minutes).
#pragma once

#include <string>
#include <utility>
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
  // Fig. 9, the void study: each column shape (W, H) is run at its void fractions (and once
  // pristine: that column has no randomness) with placements defects.seed = 1 … seeds; c = A z^b
  // is read from every run over each fit range (fits cost no runs). The first column is the
  // paper's (W = 8, rows_defects rows, every void fraction; its seed-1 runs are void_run(ε)).
  struct VoidColumn {
    int width = 8, rows = 1000;
    std::vector<double> void_fractions;  // > 0
    int seeds = 8;
    std::vector<std::pair<double, double>> fit_ranges;
  };
  std::vector<VoidColumn> void_columns;
  // Beside the voids, the zero-mass-defect model of a void (the grain kept with its contacts,
  // its mass nearly zero): a fraction ε of the grains of mass zero_mass_ratio · m, in the first column.
  double zero_mass_ratio = 0.01;
  std::vector<double> zero_mass_fractions{0.125};
  double fig2_void_fraction = 0.033, fig2_v = 0.1;
  std::vector<double> fig2_times{2, 5, 10, 15};
  // Shocks (Fig. 7): 1D, n = 3, a = 3.6e5 (Π ≈ 6e5, the value that reproduces Eq. 14).
  int grains_shock = 12600;
  double xi_fit_from = 100, xi_fit_to = 10000;
  std::vector<double> shock_v{0.1, 0.3, 1.0};
  // Spectra (Fig. 8): 1D, n = 5/2, v = 0.05.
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
