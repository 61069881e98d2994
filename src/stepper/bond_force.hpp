// The force of one 2D contact relative to the ground state, F(δ) n̂ − f0 n̂0,
// written once for every kernel (contact list, lattice rows, scalar or a row
// of eight) so that they all round alike.
//
// The bond runs from grain a to grain b; (d0x, d0z) is its ground-state vector,
// r0 its length, δ0 its overlap, (f0x, f0z) the static force on b; (dx, dz) is
// u_b − u_a. The overlap is taken without cancellation against the ground-state
// geometry: r − r0 = s/(r + r0) with s = r² − r0² = 2 d0·du + du².
#pragma once

#include "stepper/row_vector.hpp"

namespace gp::kernel {

template <class Law, class T, class C>
GP_INLINE void bond_force(const Law& law, C d0x, C d0z, C r0, C delta0, C f0x, C f0z, T dx, T dz, T& fx, T& fz) {
#ifdef GP_HACK_NOBOND
  fx = d0x * dx - f0x + delta0 * dz; fz = d0z * dz - f0z + r0 * dx; (void)law; return;
#endif
  const T bx = d0x + dx, bz = d0z + dz;
  const T sq = 2.0 * (d0x * dx + d0z * dz) + dx * dx + dz * dz;
  const T r = sqrt_of(r0 * r0 + sq);
#ifdef GP_ONE_DIV
  const T rr = r + r0;
  const T inv = 1.0 / (r * rr);  // one division: 1/(r + r0) = r·inv, 1/r = (r + r0)·inv
  const T d = delta0 - sq * (r * inv);
  const T fr = force_of(law, d) * (rr * inv);
  fx = fr * bx - f0x;
  fz = fr * bz - f0z;
#else
  const T d = delta0 - sq / (r + r0);
  const T f = force_of(law, d);
  fx = f * bx / r - f0x;
  fz = f * bz / r - f0z;
#endif
}

}  // namespace gp::kernel
