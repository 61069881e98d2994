#include "analysis/shock.hpp"

#include <algorithm>
#include <cmath>

namespace gp {

std::vector<XiPoint> xi_profile(const Simulation& strong, const Simulation& weak, const std::vector<double>& depths) {
  std::vector<XiPoint> out;
  for (double z : depths) {
    const double cs = strong.speed_at(z).c, cw = weak.speed_at(z).c;
    if (!(std::isfinite(cs) && std::isfinite(cw) && cw > 0)) continue;
    out.push_back({z, cs, cw, (cs - cw) / cw});
  }
  return out;
}

double nesterenko_speed_ratio(double f_r, double n) {
  const double p = n - 1.0;
  if (!(f_r > 1.0)) return 1.0;
  const double s = std::pow(f_r, 1.0 / p);
  if (s - 1.0 < 1e-6) return 1.0 + (p - 1.0) * (s - 1.0) / 6.0;  // series: avoids 0/0 (V²/c0² ≈ 1 + (p−1)(s−1)/3)
  const double v2 = (2.0 / p) * ((std::pow(s, p + 1.0) - 1.0) / (p + 1.0) - (s - 1.0)) / ((s - 1.0) * (s - 1.0));
  return std::sqrt(v2);
}

PeakForceProbe::PeakForceProbe(const ColumnModel& m, int halfwidth) : halfwidth_(halfwidth) {
  f0_.assign(m.rows, 0.0);
  fm_.assign(m.rows, 0.0);
  bonds_.assign(m.rows, 0);
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const int ra = m.ca[c] / m.width, rb = m.cb[c] / m.width;
    if (rb != ra + 1) continue;  // in-row bonds carry no static load
    const int z = m.depth_of_row(rb);
    f0_[z] += m.f0[c];
    bonds_[z]++;
  }
  for (int z = 0; z < m.rows; ++z)
    if (bonds_[z]) f0_[z] /= bonds_[z];
}

void PeakForceProbe::sample(const ColumnModel& m, const ColumnState& s, int front_row) {
  const int lo = std::max(0, front_row - halfwidth_ - 1), hi = std::min(m.rows - 1, front_row + halfwidth_);
  std::vector<double> sum(hi - lo + 2, 0.0);
  dispatch_force_law(m.law, [&](const auto& law) {
    for (int c = m.contact_row_begin[lo]; c < m.contact_row_begin[hi]; ++c) {
      const int ra = m.ca[c] / m.width, rb = m.cb[c] / m.width;
      if (rb != ra + 1) continue;
      sum[rb - lo] += law.contact_force(contact_overlap(m, s, c));
    }
    return 0;
  });
  for (int r = lo; r <= hi; ++r) {
    const int z = m.depth_of_row(r);
    if (bonds_[z]) fm_[z] = std::max(fm_[z], sum[r - lo] / bonds_[z]);
  }
}

}  // namespace gp
