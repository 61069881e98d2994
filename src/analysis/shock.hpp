// Strong pulses: ξ(z) = (c_strong − c_weak)/c_weak on matching depths (paper
// Eq. 10), and Nesterenko's long-wavelength prediction of it from the pulse's
// measured force amplitude.
#pragma once

#include <vector>

#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

struct XiPoint {
  double z = 0, c_strong = 0, c_weak = 0, xi = 0;
};

// ξ at each depth where both runs have a local speed.
std::vector<XiPoint> xi_profile(const Simulation& strong, const Simulation& weak, const std::vector<double>& depths);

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
