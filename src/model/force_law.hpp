// Contact law V(δ) = a δ^n for overlap δ = r_c − r > 0, zero otherwise.
// (Declared here once: ContactLaw; scene keys physics.n, physics.a give it, PhysicsDef::law().)
//
// The hot loops are templated on a law *kind* so that the common exponents
// never reach pow(): n = 2 (linear force), n = 5/2 (Hertz, δ^(3/2) = δ·√δ),
// n = 3, and any integer n (repeated multiplication). Other real n fall back
// to pow(). dispatch_force_law() picks the kind once, outside the loop.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace gp {

enum class LawKind { Quadratic, Hertz, Cubic, Integer, Generic };

// The contact law, the one type every part of grainpulse passes around: its two
// parameters and, for setup code where speed does not matter, its closed forms.
// The step kernels specialise it to a ForceLaw<K> below.
struct ContactLaw {
  double n = 2.5;  // exponent of V(δ) = a δ^n (n ≥ 2)
  double a = 1e4;  // prefactor of V (energy / length^n)

  double force(double d) const { return d > 0.0 ? a * n * std::pow(d, n - 1.0) : 0.0; }                    // f = −dV/dr
  double stiffness(double d) const { return d > 0.0 ? a * n * (n - 1.0) * std::pow(d, n - 2.0) : 0.0; }   // k = df/dδ
  double potential(double d) const { return d > 0.0 ? a * std::pow(d, n) : 0.0; }                          // V
  // Inverse of force(): the overlap that carries force f ≥ 0.
  double overlap_for_force(double f) const { return f > 0.0 ? std::pow(f / (a * n), 1.0 / (n - 1.0)) : 0.0; }
};

// Integer power by repeated squaring: exact for the small exponents we use.
inline double ipow(double x, int e) {
  double r = 1.0;
  while (e > 0) {
    if (e & 1) r *= x;
    x *= x;
    e >>= 1;
  }
  return r;
}

template <LawKind K>
struct ForceLaw {
  double n, a;
  double an;    // a n
  double ann1;  // a n (n − 1)
  int ni;       // integer n (Integer kind)

  explicit ForceLaw(const ContactLaw& p)
      : n(p.n), a(p.a), an(p.a * p.n), ann1(p.a * p.n * (p.n - 1.0)), ni(int(std::lround(p.n))) {}

  // δ^(n−1): the shape of the contact force.
  inline double pow_nm1(double d) const {
    if constexpr (K == LawKind::Quadratic) return d;
    else if constexpr (K == LawKind::Hertz) return d * std::sqrt(d);
    else if constexpr (K == LawKind::Cubic) return d * d;
    else if constexpr (K == LawKind::Integer) return ipow(d, ni - 1);
    else return std::pow(d, n - 1.0);
  }
  // Repulsive force magnitude f(δ) = a n δ^(n−1); zero when not touching.
  inline double contact_force(double d) const { return d > 0.0 ? an * pow_nm1(d) : 0.0; }
  // Stiffness k(δ) = df/dδ = a n (n−1) δ^(n−2).
  inline double stiffness(double d) const {
    if (d <= 0.0) return 0.0;
    if constexpr (K == LawKind::Quadratic) return ann1;
    else if constexpr (K == LawKind::Hertz) return ann1 * std::sqrt(d);
    else if constexpr (K == LawKind::Cubic) return ann1 * d;
    else if constexpr (K == LawKind::Integer) return ann1 * ipow(d, ni - 2);
    else return ann1 * std::pow(d, n - 2.0);
  }
  // Pair energy V(δ) = a δ^n.
  inline double potential(double d) const { return d > 0.0 ? a * d * pow_nm1(d) : 0.0; }
};

inline LawKind law_kind_for(double n) {
  if (n == 2.0) return LawKind::Quadratic;
  if (n == 2.5) return LawKind::Hertz;
  if (n == 3.0) return LawKind::Cubic;
  if (n == std::floor(n) && n <= 64.0) return LawKind::Integer;
  return LawKind::Generic;
}

inline const char* law_kind_name(LawKind k) {
  switch (k) {
    case LawKind::Quadratic: return "quadratic (n=2)";
    case LawKind::Hertz: return "hertz (n=5/2, d*sqrt(d))";
    case LawKind::Cubic: return "cubic (n=3)";
    case LawKind::Integer: return "integer n (repeated multiplication)";
    case LawKind::Generic: return "generic n (pow)";
  }
  return "?";
}

// Calls fn(ForceLaw<K>{p}) with the specialised law for p.n.
template <class Fn>
decltype(auto) dispatch_force_law(const ContactLaw& p, Fn&& fn) {
  switch (law_kind_for(p.n)) {
    case LawKind::Quadratic: return fn(ForceLaw<LawKind::Quadratic>(p));
    case LawKind::Hertz: return fn(ForceLaw<LawKind::Hertz>(p));
    case LawKind::Cubic: return fn(ForceLaw<LawKind::Cubic>(p));
    case LawKind::Integer: return fn(ForceLaw<LawKind::Integer>(p));
    case LawKind::Generic: break;
  }
  return fn(ForceLaw<LawKind::Generic>(p));
}

}  // namespace gp
