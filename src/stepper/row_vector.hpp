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
#include <type_traits>

#include "stepper/kernel_law.hpp"

// RowVec values pass only between always-inlined functions, so the note that a
// 64-byte vector argument's ABI depends on AVX-512 being enabled does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gp::kernel {

using RowVec = double __attribute__((vector_size(64)));
using RowMask = long long __attribute__((vector_size(64)));  // lane selectors and shuffle indices

// Scalars and lane vectors alike.
template <class T>
inline constexpr bool kIsLanes = !std::is_arithmetic_v<T>;
template <class T>
inline constexpr int kLanes = int(sizeof(T) / sizeof(double));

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

// Two rows side by side: every operation is issued for both, so the core has two
// independent sqrt/div chains in flight (a plain struct: GCC spills a 128-byte
// vector type to the stack, but keeps two RowVecs in registers).
struct RowPair {
  RowVec a, b;
};
GP_INLINE RowPair pair_of(RowVec a, RowVec b) { return {a, b}; }
#define GP_PAIR_OP(op)                                                                                 \
  GP_INLINE RowPair operator op(RowPair x, RowPair y) { return {x.a op y.a, x.b op y.b}; }           \
  GP_INLINE RowPair operator op(double s, RowPair y) { return {s op y.a, s op y.b}; }                \
  GP_INLINE RowPair operator op(RowPair x, double s) { return {x.a op s, x.b op s}; }
GP_PAIR_OP(+)
GP_PAIR_OP(-)
GP_PAIR_OP(*)
GP_PAIR_OP(/)
#undef GP_PAIR_OP
GP_INLINE RowPair operator-(RowPair x) { return {-x.a, -x.b}; }

template <class T>
GP_INLINE T sqrt_of(T x) {
  if constexpr (std::is_same_v<T, RowPair>) {
    return {sqrt_of(x.a), sqrt_of(x.b)};
  } else if constexpr (kIsLanes<T>) {
    T r;
    for (int i = 0; i < kLanes<T>; ++i) r[i] = std::sqrt(x[i]);
    return r;
  } else {
    return std::sqrt(x);
  }
}

// max(0, d), as std::max(0.0, d): +0 for d ≤ 0 and for NaN.
template <class T>
GP_INLINE T positive_part(T d) {
  if constexpr (std::is_same_v<T, RowPair>) {
    return {positive_part(d.a), positive_part(d.b)};
  } else if constexpr (kIsLanes<T>) {
    const T zero = {};
    return zero < d ? d : zero;
  } else {
    return std::max(0.0, d);
  }
}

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

// δ^(n−1) of a kernel law for a scalar or lanes, the same arithmetic as Law::pow_nm1.
template <int N, class T>
GP_INLINE T pow_nm1_of(const IntegerLaw<N>& law, T d) {
  if constexpr (std::is_same_v<T, RowPair>) return {pow_nm1_of(law, d.a), pow_nm1_of(law, d.b)};
  else return ipow_of(d, N - 1);
}
template <LawKind K, class T>
GP_INLINE T pow_nm1_of(const ForceLaw<K>& law, T d) {
  if constexpr (std::is_same_v<T, RowPair>) return {pow_nm1_of(law, d.a), pow_nm1_of(law, d.b)};
  else if constexpr (!kIsLanes<T>) return law.pow_nm1(d);
  else if constexpr (K == LawKind::Quadratic) return d;
  else if constexpr (K == LawKind::Hertz) return d * sqrt_of(d);
  else if constexpr (K == LawKind::Cubic) return d * d;
  else if constexpr (K == LawKind::Integer) return ipow_of(d, law.ni - 1);
  else {
    T r;
    for (int i = 0; i < kLanes<T>; ++i) r[i] = law.pow_nm1(d[i]);
    return r;
  }
}

// Repulsive force a n δ^(n−1) for δ > 0, +0 otherwise (kernel_law.hpp's force_of_overlap).
template <class Law, class T>
GP_INLINE T force_of(const Law& law, T d) {
  return law.an * pow_nm1_of(law, positive_part(d));
}

}  // namespace gp::kernel

#pragma GCC diagnostic pop
