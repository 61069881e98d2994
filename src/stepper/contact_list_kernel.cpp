#include "stepper/contact_list_kernel.hpp"

#include <algorithm>
#include <cmath>

#include "stepper/kernel_law.hpp"

namespace gp::kernel {

namespace {

template <class Law>
void accumulate(const ColumnModel& m, ColumnState& s, int row0, const Law& law) {
  const std::size_t g0 = std::size_t(row0) * m.width, N = m.grain_count();
  std::fill(s.ax.begin() + g0, s.ax.end(), 0.0);
  std::fill(s.az.begin() + g0, s.az.end(), 0.0);
  const double* __restrict ux = s.ux.data();
  const double* __restrict uz = s.uz.data();
  double* __restrict ax = s.ax.data();
  double* __restrict az = s.az.data();
  const double* __restrict im = m.inv_mass.data();
  const std::size_t nc = m.contact_count();
  for (std::size_t c = m.contact_row_begin[row0]; c < nc; ++c) {
    const int a = m.ca[c], b = m.cb[c];
    const double dx = ux[b] - ux[a], dz = uz[b] - uz[a];
    const double bx = m.d0x[c] + dx, bz = m.d0z[c] + dz;
    const double sq = 2.0 * (m.d0x[c] * dx + m.d0z[c] * dz) + dx * dx + dz * dz;
    const double r0 = m.r0[c];
    const double r = std::sqrt(r0 * r0 + sq);
    const double d = m.delta0[c] - sq / (r + r0);
    const double f = law.contact_force(d);
    const double fx = f * bx / r - m.f0x[c];
    const double fz = f * bz / r - m.f0z[c];
    ax[b] += fx * im[b];
    az[b] += fz * im[b];
    ax[a] -= fx * im[a];
    az[a] -= fz * im[a];
  }
  if (!m.residual_fz.empty())
    for (std::size_t i = g0; i < N; ++i) {
      ax[i] += m.residual_fx[i] * im[i];
      az[i] += m.residual_fz[i] * im[i];
    }
}

}  // namespace

void contact_list_accelerations(const ColumnModel& m, ColumnState& s, int row0) {
  dispatch_force_law(m.law, [&](const auto& law) {
    accumulate(m, s, row0, law);
    return 0;
  });
}

}  // namespace gp::kernel
