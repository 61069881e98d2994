// Strong pulses: ξ(z) = (c_strong − c_weak)/c_weak on matching depths (paper
// Eq. 10), its shape (the exponential sum of Eq. 14 against a power law, and
// the local logarithmic slope), its shallow limit, and Nesterenko's long-
// wavelength prediction of it from the pulse's measured force amplitude.
#pragma once

#include <vector>

#include "analysis/exponential_fit.hpp"
#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

struct XiPoint {
  double z = 0, c_strong = 0, c_weak = 0, xi = 0;
};

// ξ at each depth where both runs have a local speed.
std::vector<XiPoint> xi_profile(const Simulation& strong, const Simulation& weak, const std::vector<double>& depths);

// The paper's dimensionless strength Π = v² a^(1/(n−1)) / g^(n/(n−1)) (m = r_c = 1; in 1D the
// dynamics depend on a, v and g only through it), and Φ = Π^((n−1)/n) = a^(1/n) v^(2(n−1)/n) / g,
// the contact-force scale of a kick v into an uncompressed chain in units of one grain's weight:
// about the depth at which the static load reaches the pulse's force.
double shock_pi(double v, double a, double n, double g);
double shock_phi(double v, double a, double n, double g);

// ξ as z → 0 when c_weak is measured with a finite kick v_weak (as the paper and Fig. 7 do): with
// no static load both kicks make solitary waves of one shape (an uncompressed chain has no length
// or force scale of its own), and speeds scale as v^((n−2)/n), so
// ξ → (v / v_weak)^((n−2)/n) − 1, finite. Against the v → 0 limit c0(z) ∝ z^((n−2)/(2(n−1))) it
// diverges as z^(−(n−2)/(2(n−1))).
double shallow_xi_limit(double v, double v_weak, double n);

// d ln y / d ln z at each point: the least-squares slope of ln y on ln z over the points within
// ±half_decades of it (in log10 z); NaN where fewer than 3 points (or y ≤ 0) fall inside.
std::vector<double> local_log_slope(const std::vector<double>& z, const std::vector<double>& y, double half_decades);

// Is ξ(z) a power law? Over the points in [from, to]: the exponential sum of Eq. (14) with
// `terms` terms, the power law ln ξ = intercept + slope ln z, each one's rms residual in ln ξ
// (relative residuals, so the two are compared on the same footing), and the curvature of
// ln ξ in ln z — the c2 of ln ξ = c0 + c1 ln z + c2 (ln z)², zero for a power law, with its
// ordinary least-squares error (nominal: neighbouring ξ share part of their c(z) windows).
struct XiShape {
  ExponentialSumFit exp_sum;
  PowerLawFit power_law;
  double exp_rms_ln = 0, power_rms_ln = 0;
  double log_curvature = 0, log_curvature_err = 0;
  int points = 0;
};
XiShape analyse_xi_shape(const std::vector<double>& z, const std::vector<double>& xi, double from, double to, int terms = 3);

// Solitary-wave speed / c0 in Nesterenko's long-wave theory, for a force
// law F ∝ δ^p (p = n − 1) with static force F0 and pulse force amplitude Fm,
// f_r = Fm/F0 ≥ 1. The travelling wave's peak condition
// ∫_{ξ0}^{ξm} [m V² (ξ − ξ0) − (F(ξ) − F(ξ0))] dξ = 0 gives, with s = f_r^(1/p),
//     V²/c0² = (2/p) [ (s^(p+1) − 1)/(p+1) − (s − 1) ] / (s − 1)²,
// which for p = 3/2 is physics.md's (1/(f_r^(2/3) − 1)) sqrt((4/15)(3 + 2 f_r^(5/3) − 5 f_r^(2/3)))
// and for p = 2 is sqrt((s + 2)/3). Tends to 1 as f_r → 1.
double nesterenko_speed_ratio(double f_r, double n);

// Largest contact force seen at each depth while the pulse passes. The
// Simulation is advanced from outside in short chunks; after each, sample()
// scans the contacts within ±halfwidth rows of the front. Depth z indexes
// the bonds below the grain/row at depth z (1D: one contact; 2D: the mean
// over the row's bonds to the row below, i.e. the plane-wave force per bond).
class PeakForceProbe {
 public:
  explicit PeakForceProbe(const ColumnModel& m, int halfwidth = 64);
  void sample(const ColumnModel& m, const ColumnState& s, int front_row);
  const std::vector<double>& static_force() const { return f0_; }  // F0(z)
  const std::vector<double>& peak_force() const { return fm_; }    // Fm(z) (0 where never sampled)

 private:
  int halfwidth_;
  std::vector<double> f0_, fm_;
  std::vector<int> bonds_;  // bonds below each depth
};

}  // namespace gp
