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
  // 2D pristine (Figs. 5, 6): W = 8, H rows. The weak pulses run in an 8 × 8000 column (aspect ratio
  // 1000); the strong ones in 8 × 2000 (rows_2d_strong): the column ahead of a pulse is exactly at rest,
  // so the rows below change nothing until the pulse gets there, and a strong kick has relaxed to the
  // weak speed (ξ < 1 %) long before z = 1800. 8000 rows cost ~20 s per run, 2000 rows ~2 s.
  int rows_2d = 8000;
  double fit_from_2d = 100, fit_to_2d = 6000;
  int rows_2d_strong = 2000;
  std::vector<double> strong_v_2d{0.1, 0.5};
  // Weak-pulse slopes beyond Figs. 3–6 (n = 5/2 and 6 are theirs): the same columns, 1D and 2D.
  std::vector<double> extra_slope_n{3.0, 10.0};
  // Sideways noise (issue 19, deliverable 3): every free grain of a 2D column displaced sideways by a
  // uniform random amount in [−x, x] at t = 0 (impulse.sideways_noise), x in grain diameters.
  std::vector<double> noise_amplitudes{1e-12, 1e-6};
  // The noisy weak pulses of Figs. 5, 6 run in the rows_2d column to noise_until_depth: with noise the
  // pristine lattice buckles, deepest rows first, and in 8000 rows (n = 5/2) the buckled column's own
  // motion outweighs the pulse from z ≈ 2000 on (measured: the front stalls at 1964–1987 for both
  // amplitudes). A second, shorter column (noise_rows_short) shows how that depends on the height.
  double noise_until_depth = 1500;
  int noise_rows_short = 2000;
  // Fig. 9 with sideways noise: these void fractions (a subset of void_fractions, 0 included).
  std::vector<double> noise_void_fractions{0.0, 0.05, 0.125};
  // 2D columns with voids / mass defects (Figs. 1, 2, 9, 10, 11).
  int rows_defects = 1000;
  double fit_from_defects = 30, fit_to_defects = 740;  // c(z) over z(1 ± 0.2) needs the front at 1.2 z ≤ 0.9 H
  std::vector<double> void_fractions{0.0, 0.025, 0.05, 0.075, 0.10, 0.125};
  std::vector<double> mass_fractions{0.0, 0.1, 0.3, 0.5};
  double mass_ratio = 2.0;  // Figs. 10, 11 (the paper does not state its ratio)
  // Light and heavy defects (issue 19, deliverable 5): the collapse of m̄^(1/3) c for each ratio μ,
  // over the same fractions, 1D and 2D; mass_ratio is one of them.
  std::vector<double> mass_ratios{0.1, 0.5, 2.0, 5.0};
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
  // Shocks (Figs. 7, 7b–d): laws n at a = shock_a(n) (n = 3: 3.6e5, Π ≈ 6e5 at v = 1, the value that
  // reproduces Eq. 14), kicks v; 1D chains of grains_shock grains, 2D W = 8 columns of rows_shock_2d rows.
  int grains_shock = 12600, rows_shock_2d = 2000;
  double xi_fit_from = 100, xi_fit_to = 10000, xi_fit_to_2d = 1500;
  std::vector<double> shock_n{2.5, 3.0, 6.0, 10.0};
  std::vector<double> shock_v{0.1, 0.3, 1.0};
  // Spectra (Figs. 8, 8b): n = 5/2, v = 0.05, 1D and 2D (W = 8) columns of grains_spectra grains (rows).
  int grains_spectra = 2500;
  std::vector<double> spectra_depths{100, 200, 400, 800, 1600};
  // 3D columns (fcc, periodic in x and y; issue 14). The pristine weak pulses run in a W = B = 4
  // cross-section: a pristine column's layers move as whole planes, so the cross-section does not
  // change c(z) (4 × 4 and 8 × 8 give the same c(z) to every printed digit at 400 layers, measured),
  // and a 4 × 4 layer costs a quarter of an 8 × 8 one. Voids need the wider column to average over:
  // W = B = width_3d_voids, at each void fraction with placements defects.seed = 1 … seeds_3d.
  // The void columns are the set's dearest runs per grain: their damped relaxation runs ~40 time units
  // (8 × 8 × 150: 9.5 s at ε = 5 %, 16 s at 12.5 % on the layer kernel, measured), so the full set
  // keeps them at 300 layers.
  int layers_3d = 1500;
  double fit_from_3d = 100, fit_to_3d = 1100;
  int width_3d_voids = 8, layers_3d_voids = 300;
  double fit_from_3d_voids = 30, fit_to_3d_voids = 220;  // c(z) over z(1 ± 0.2) needs the front at 1.2 z ≤ 0.9 H
  std::vector<double> void_fractions_3d{0.05, 0.10, 0.125};
  int seeds_3d = 2;
  // 2D runs use integrator.tolerance = 1e-2 (dt ≈ 3× the default; c changes by ≤ 0.1 %, measured).
  double tolerance_2d = 1e-2;
  int jobs = 2;
};

FigureConfig make_config(bool quick);

// "0.01" → "0.01": compact number for run names and labels.
std::string num_label(double x);

}  // namespace gp::figures
