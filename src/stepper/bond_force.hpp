// The force of one 2D contact relative to the ground state, F(δ) n̂ − f0 n̂0,
// written once for every kernel (contact list, lattice rows, scalar or a row
// of eight) so that they all round alike.
//
// The bond runs from grain a to grain b; (d0x, d0z) is its ground-state vector,
// r0 its length, δ0 its overlap, (f0x, f0z) the static force on b; (dx, dz) is
// u_b − u_a. The overlap is taken without cancellation against the ground-state
// geometry: r − r0 = s/(r + r0) with s = r² − r0² = 2 d0·du + du².
//
// The square root and the division are what the 2D step spends its time on (the
// core's one divide/sqrt unit; measured: the bond pass alone runs at that unit's
// throughput), so a bond takes one division: 1/(r (r + r0)) gives both 1/(r + r0)
// and 1/r. This rounds differently from s/(r + r0) and F bx/r (a few ulp, far
// below any physical difference); every kernel uses this function, and the static
// forces f0x, f0z are this function at rest (static_bond_force), so a grain
// whose neighbourhood is at rest still feels exactly zero force.
#pragma once

#include "stepper/row_vector.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // RowVec arguments of inlined functions (see row_vector.hpp)

namespace gp::kernel {

template <class Law, class T, class C>
GP_INLINE void bond_force(const Law& law, C d0x, C d0z, C r0, C delta0, C f0x, C f0z, T dx, T dz, T& fx, T& fz) {
  const T bx = d0x + dx, bz = d0z + dz;
  const T sq = 2.0 * (d0x * dx + d0z * dz) + dx * dx + dz * dz;
  const T r = sqrt_of(r0 * r0 + sq);
  const T rr = r + r0;
  const T inv = 1.0 / (r * rr);  // the one division: 1/(r + r0) = r·inv and 1/r = (r + r0)·inv
  const T d = delta0 - sq * (r * inv);
  const T f_over_r = force_of(law, d) * (rr * inv);
  fx = f_over_r * bx - f0x;
  fz = f_over_r * bz - f0z;
}

// The same force in 3D: (d0x, d0y, d0z) the ground-state vector, (dx, dy, dz) = u_b − u_a.
template <class Law, class T, class C>
GP_INLINE void bond_force_3d(const Law& law, C d0x, C d0y, C d0z, C r0, C delta0, C f0x, C f0y, C f0z, T dx, T dy, T dz,
                             T& fx, T& fy, T& fz) {
  const T bx = d0x + dx, by = d0y + dy, bz = d0z + dz;
  const T sq = 2.0 * (d0x * dx + d0y * dy + d0z * dz) + dx * dx + dy * dy + dz * dz;
  const T r = sqrt_of(r0 * r0 + sq);
  const T rr = r + r0;
  const T inv = 1.0 / (r * rr);
  const T d = delta0 - sq * (r * inv);
  const T f_over_r = force_of(law, d) * (rr * inv);
  fx = f_over_r * bx - f0x;
  fy = f_over_r * by - f0y;
  fz = f_over_r * bz - f0z;
}

template <class Law>
inline void static_bond_force_3d(const Law& law, double d0x, double d0y, double d0z, double r0, double delta0, double& f0x,
                                 double& f0y, double& f0z) {
  bond_force_3d(law, d0x, d0y, d0z, r0, delta0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, f0x, f0y, f0z);
}

// (f0x, f0z) of a bond at rest: what bond_force() computes for du = 0 without the
// static term, so that bond_force() at rest returns exactly zero.
template <class Law>
inline void static_bond_force(const Law& law, double d0x, double d0z, double r0, double delta0, double& f0x, double& f0z) {
  bond_force(law, d0x, d0z, r0, delta0, 0.0, 0.0, 0.0, 0.0, f0x, f0z);
}

}  // namespace gp::kernel

#pragma GCC diagnostic pop
