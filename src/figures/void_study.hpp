// The void study behind Fig. 9: how the pulse speed c(z) of a 2D column falls
// with the void fraction ε, over several void placements (defects.seed),
// widths, depths and fit ranges, with both ways of reading a prefactor off
// c = A z^b:
//   exponent held at 1/6: ln A = mean(ln c) − mean(ln z)/6 over the range;
//   exponent free (the paper's protocol): least squares of ln c against ln z.
// On one depth grid both share mean(ln c), so for a column and the pristine
// one fitted on the same grid
//   ln(A_free/A0_free) = ln(A_fixed/A0_fixed) − (b − b0)·L,   L = mean(ln z):
// the free prefactor is the fixed one times the change of the fitted exponent
// carried from the data back to z = 1 (L ≈ 5 for z = 30…740). That identity
// is why the protocols differ, and it is reported with the numbers.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run/simulation.hpp"

namespace gp::figures {

// Mean, sample standard deviation and standard error of the mean (NaN where undefined).
struct MeanSe {
  double mean = NAN, sd = NAN, se = NAN;
  int n = 0;
};
MeanSe mean_se(const std::vector<double>& v);
nlohmann::json to_json(const MeanSe& m);

// The depths at which the study reads c(z) over [from, to]: 16 per decade, as Simulation::fit().
std::vector<double> study_depths(double from, double to);

// One run's c(z) on the range's depth grid and both fits over it.
struct RangeFit {
  bool complete = false;         // c measured at every grid depth (else the fits are NaN)
  double A_fixed = NAN;          // c = A z^(1/6)
  double A_free = NAN, b = NAN;  // c = A z^b
  double mean_ln_z = NAN;        // L of the identity above
  double var_ln_z = NAN;         // spread of the grid's ln z
  int points = 0;
};
RangeFit fit_over(const Simulation& s, double from, double to);

// A column of the study against its pristine twin, for one fit range: A/A0 for
// each protocol and b − b0, per void fraction and placement.
struct VoidSample {
  double eps = 0;  // the column's actual void fraction
  int seed = 0;
  RangeFit fit;
};
struct VoidRangeStudy {
  double from = 0, to = 0, mean_ln_z = NAN;
  RangeFit pristine;
  struct ByEps {
    double eps_nominal = 0;
    MeanSe eps, rel_fixed, rel_free, db;  // over placements
  };
  std::vector<ByEps> by_eps;
  // Per placement: k of A/A0 = 1 − kε, i.e. the slope of the least-squares line of A/A0
  // against 1 − ε through the pristine point (1, 1) and the placement's columns; β = d(b − b0)/dε
  // the same way. The means and standard errors are over placements (their scatter, not a
  // nominal fit error).
  MeanSe k_fixed, k_free, k_difference, beta;  // k_difference = k_fixed − k_free, paired by placement
  double k_difference_from_beta = NAN;         // −L·β: what the identity says the difference is
  std::vector<int> seeds_used;                  // placements with every ε of the column complete
  std::vector<double> k_fixed_by_seed, k_free_by_seed;  // parallel to seeds_used
  // How strongly A and b of the free fit move together: the least-squares correlation of ln A and b
  // for one fit, −L/√(L² + var ln z), and the one measured over placements (ln(A/A0)_free against
  // b − b0, each about its own ε's mean, pooled over ε).
  double corr_fit = NAN, corr_placements = NAN;
};
// samples: every completed void column (any ε, any seed) of one shape; eps_nominal: the ε the
// column was asked for, parallel to samples.
VoidRangeStudy study_range(const RangeFit& pristine, const std::vector<VoidSample>& samples,
                           const std::vector<double>& eps_nominal, double from, double to);
nlohmann::json to_json(const VoidRangeStudy& r);

// The kinetic energy moving sideways at the end of a run, in the rows the pulse has
// passed (more than `behind` rows above the tracked front): the paper says the energy voids
// take from the pulse "ends up being transported approximately horizontally at the depth in
// which a void is present".
struct SidewaysEnergy {
  double injected = 0;
  double max_rel = 0;              // largest Σ ½ m vx² over the run (stats().sideways_ke_max) / injected
  double final_rel = 0;            // Σ ½ m vx² over the whole column at the end / injected
  double behind_sideways_rel = 0;  // Σ ½ m vx² behind the pulse / injected
  double behind_vertical_rel = 0;  // Σ ½ m vz² behind the pulse / injected
  // Grains touching a void site (its lattice neighbours) against the other grains behind the pulse.
  double near_void_grain_fraction = NAN;  // of the grains behind the pulse
  double near_void_share = NAN;           // of the sideways KE behind the pulse
  double near_over_away = NAN;            // mean sideways KE per grain, near a void / away from voids
};
SidewaysEnergy sideways_energy(const Simulation& s, double behind = 50);
nlohmann::json to_json(const SidewaysEnergy& e);

}  // namespace gp::figures
