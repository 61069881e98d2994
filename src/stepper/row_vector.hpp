// One row of the paper's W = 8 lattice as a value: eight doubles that the
// compiler keeps in one AVX-512 register (two AVX2, four SSE2 registers in the
// other SIMD clones), with the lattice's periodic neighbour as a lane rotation.
//
// GCC vector extensions, not intrinsics, so that the same source compiles in
// every clone of GP_SIMD_CLONES. Each operation is the lane-wise IEEE
// operation, rounded exactly like the scalar one: a row kernel written with
// RowVec gives, lane for lane, the bits of the same expression in doubles.
#pragma once

#include <cmath>
#include <cstring>

#include "stepper/kernel_law.hpp"

namespace gp::kernel {

using RowVec = double __attribute__((vector_size(64)));
using RowMask = long long __attribute__((vector_size(64)));  // lane selectors and shuffle indices

GP_INLINE RowVec load_row8(const double* p) {
  RowVec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
GP_INLINE void store_row8(double* p, RowVec v) { std::memcpy(p, &v, sizeof v); }
GP_INLINE RowVec splat8(double x) { return RowVec{x, x, x, x, x, x, x, x}; }
// Lane j ← x[j+1] and x[j−1], periodic in j.
GP_INLINE RowVec next8(RowVec x) { return __builtin_shuffle(x, RowMask{1, 2, 3, 4, 5, 6, 7, 0}); }
GP_INLINE RowVec prev8(RowVec x) { return __builtin_shuffle(x, RowMask{7, 0, 1, 2, 3, 4, 5, 6}); }
GP_INLINE RowVec select8(RowMask m, RowVec a, RowVec b) { return m ? a : b; }
inline constexpr RowMask kLane0 = {-1, 0, 0, 0, 0, 0, 0, 0};
inline constexpr RowMask kLane7 = {0, 0, 0, 0, 0, 0, 0, -1};

GP_INLINE RowVec sqrt_of(RowVec x) {
  RowVec r;
  for (int i = 0; i < 8; ++i) r[i] = std::sqrt(x[i]);
  return r;
}
GP_INLINE double sqrt_of(double x) { return std::sqrt(x); }

// max(0, d), as std::max(0.0, d): +0 for d ≤ 0 and for NaN.
GP_INLINE RowVec positive_part(RowVec d) {
  const RowVec zero = {};
  return zero < d ? d : zero;
}
GP_INLINE double positive_part(double d) { return std::max(0.0, d); }

// x^e by ipow()'s repeated squaring, the same multiplications in every lane.
template <class T>
GP_INLINE T ipow_of(T x, int e) {
  T r = T{} + 1.0;
  while (e > 0) {
    if (e & 1) r *= x;
    x *= x;
    e >>= 1;
  }
  return r;
}

// δ^(n−1) of a kernel law for a scalar or a row, the same arithmetic as Law::pow_nm1.
template <int N>
GP_INLINE RowVec pow_nm1_of(const IntegerLaw<N>&, RowVec d) {
  return ipow_of(d, N - 1);
}
template <LawKind K>
GP_INLINE RowVec pow_nm1_of(const ForceLaw<K>& law, RowVec d) {
  if constexpr (K == LawKind::Quadratic) return d;
  else if constexpr (K == LawKind::Hertz) return d * sqrt_of(d);
  else if constexpr (K == LawKind::Cubic) return d * d;
  else if constexpr (K == LawKind::Integer) return ipow_of(d, law.ni - 1);
  else {
    RowVec r;
    for (int i = 0; i < 8; ++i) r[i] = law.pow_nm1(d[i]);
    return r;
  }
}
template <class Law>
GP_INLINE double pow_nm1_of(const Law& law, double d) {
  return law.pow_nm1(d);
}

// Repulsive force a n δ^(n−1) for δ > 0, +0 otherwise (kernel_law.hpp's force_of_overlap).
template <class Law, class T>
GP_INLINE T force_of(const Law& law, T d) {
  return law.an * pow_nm1_of(law, positive_part(d));
}

}  // namespace gp::kernel
