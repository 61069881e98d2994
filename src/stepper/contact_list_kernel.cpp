#include "stepper/contact_list_kernel.hpp"

#include <algorithm>
#include <cmath>

#include "stepper/bond_force.hpp"
#include "stepper/kernel_law.hpp"

namespace gp::kernel {

namespace {

template <class Law>
void accumulate(const ColumnModel& m, ColumnState& s, int row0, const Law& law) {
  const std::size_t g0 = std::size_t(row0) * m.layer_size(), N = m.grain_count();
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
    double fx, fz;
    bond_force(law, m.d0x[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0z[c], ux[b] - ux[a], uz[b] - uz[a], fx, fz);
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

// The same in 3D, with the y components.
template <class Law>
void accumulate_3d(const ColumnModel& m, ColumnState& s, int row0, const Law& law) {
  const std::size_t g0 = std::size_t(row0) * m.layer_size(), N = m.grain_count();
  std::fill(s.ax.begin() + g0, s.ax.end(), 0.0);
  std::fill(s.ay.begin() + g0, s.ay.end(), 0.0);
  std::fill(s.az.begin() + g0, s.az.end(), 0.0);
  const double* __restrict ux = s.ux.data();
  const double* __restrict uy = s.uy.data();
  const double* __restrict uz = s.uz.data();
  double* __restrict ax = s.ax.data();
  double* __restrict ay = s.ay.data();
  double* __restrict az = s.az.data();
  const double* __restrict im = m.inv_mass.data();
  const std::size_t nc = m.contact_count();
  for (std::size_t c = m.contact_row_begin[row0]; c < nc; ++c) {
    const int a = m.ca[c], b = m.cb[c];
    double fx, fy, fz;
    bond_force_3d(law, m.d0x[c], m.d0y[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0y[c], m.f0z[c], ux[b] - ux[a],
                  uy[b] - uy[a], uz[b] - uz[a], fx, fy, fz);
    ax[b] += fx * im[b];
    ay[b] += fy * im[b];
    az[b] += fz * im[b];
    ax[a] -= fx * im[a];
    ay[a] -= fy * im[a];
    az[a] -= fz * im[a];
  }
  if (!m.residual_fz.empty())
    for (std::size_t i = g0; i < N; ++i) {
      ax[i] += m.residual_fx[i] * im[i];
      ay[i] += m.residual_fy[i] * im[i];
      az[i] += m.residual_fz[i] * im[i];
    }
}

}  // namespace

void contact_list_accelerations(const ColumnModel& m, ColumnState& s, int row0) {
  if (!s.uy.empty())
    dispatch_kernel_law(m.law, [&](const auto& law) { accumulate_3d(m, s, row0, law); });
  else
    dispatch_kernel_law(m.law, [&](const auto& law) { accumulate(m, s, row0, law); });
}

}  // namespace gp::kernel
