// Force laws as the step kernels see them, and the SIMD clone attribute.
//
// The kernels are vectorised loops, so the "not touching" branch of the force
// law is written as a select on the overlap, max(0, δ), which the compiler
// turns into a vector max: an·(max(0,δ))^(n−1) equals ForceLaw::contact_force(δ)
// bit for bit (both give +0 for δ ≤ 0 and for NaN, since δ^(n−1) of +0 is +0).
//
// The paper's integer exponents n = 6 and 10 are specialised at compile time so
// ipow's loop unrolls (and vectorises) into the same multiplications it performs
// at run time; other integers run ipow's loop; the other kinds come straight
// from model/force_law.hpp.
//
// GP_SIMD_CLONES compiles a kernel entry point for AVX-512, AVX2 and baseline
// x86-64 and picks one at load time. Results are identical on every clone: the
// core is built with -ffp-contract=off (no FMA), and vector add/mul/div/sqrt
// round exactly like their scalar forms. Kernel bodies are GP_INLINE so they
// are compiled inside each clone.
#pragma once

#include <algorithm>
#include <cmath>

#include "model/force_law.hpp"

#define GP_INLINE [[gnu::always_inline]] inline
#define GP_INLINE_LAMBDA __attribute__((always_inline))

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(GP_NO_SIMD_CLONES)
#define GP_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GP_SIMD_CLONES
#endif

namespace gp::kernel {

// Integer n known at compile time: the same repeated squaring as ipow(), unrolled.
template <int N>
struct IntegerLaw {
  double an;
  explicit IntegerLaw(const ContactLaw& p) : an(p.a * p.n) {}
  GP_INLINE double pow_nm1(double d) const { return ipow(d, N - 1); }
};

// Repulsive force a n δ^(n−1) for δ > 0, +0 otherwise (see the header comment).
template <class Law>
GP_INLINE double force_of_overlap(const Law& law, double d) {
  const double dp = std::max(0.0, d);
  return law.an * law.pow_nm1(dp);
}

// Calls fn(law) with the most specialised law object for p.n. Pass a lambda
// marked GP_INLINE_LAMBDA so its body is compiled inside the caller's SIMD clone.
template <class Fn>
GP_INLINE void dispatch_kernel_law(const ContactLaw& p, Fn&& fn) {
  if (law_kind_for(p.n) == LawKind::Integer) {
    switch (int(std::lround(p.n))) {
      case 6: return fn(IntegerLaw<6>(p));
      case 10: return fn(IntegerLaw<10>(p));
      default: break;
    }
  }
  switch (law_kind_for(p.n)) {
    case LawKind::Quadratic: return fn(ForceLaw<LawKind::Quadratic>(p));
    case LawKind::Hertz: return fn(ForceLaw<LawKind::Hertz>(p));
    case LawKind::Cubic: return fn(ForceLaw<LawKind::Cubic>(p));
    case LawKind::Integer: return fn(ForceLaw<LawKind::Integer>(p));
    case LawKind::Generic: break;
  }
  return fn(ForceLaw<LawKind::Generic>(p));
}

}  // namespace gp::kernel
