// How each fixed-step integrator treats one harmonic normal mode x'' = −ω² x.
//
// One step of a linear integrator maps the mode's state by an amplification
// matrix A(ω dt); its eigenvalue λ near e^{iωdt} carries the whole error:
// arg λ / (ω dt) − 1 is the relative frequency (phase) error, |λ| − 1 the
// amplitude error per step (zero for the symplectic Verlet and Yoshida,
// negative — damping — for Gear), and spectral radius > 1 is instability.
// The stability limits and the auto time step (run/time_step.cpp) come from
// these matrices rather than from asymptotic formulas, so they hold at any ω dt.
#pragma once

#include <complex>

#include "scene/scene.hpp"

namespace gp {

struct ModeResponse {
  std::complex<double> lambda;  // principal eigenvalue (the one that approximates e^{iωdt})
  double spectral_radius = 0;   // max |eigenvalue|: > 1 means the mode grows
  double phase_error = 0;       // arg λ / (ω dt) − 1
  double amplitude_error = 0;   // |λ| − 1 per step
  // Error of the step relative to the exact rotation, per radian of phase:
  // |λ − e^{iωdt}| / (ω dt). This is what integrator.tolerance bounds for the fastest mode.
  double error_per_radian = 0;
};

// Response of a fixed-step method (Verlet, Yoshida4, Gear3) at x = ω dt. Throws for DormandPrince.
ModeResponse mode_response(Method m, double omega_dt);

// Largest ω dt for which every mode stays bounded: Verlet 2, Yoshida4 ≈ 1.57340, Gear3 ≈ 1.41421 (= √2 to 1e-10).
// DormandPrince: +inf (its substeps are chosen by the error controller, dt is only the sampling interval).
double stability_limit_omega_dt(Method m);

// Largest ω dt whose error_per_radian stays ≤ tol (bisection on mode_response), capped at half the stability limit.
double omega_dt_for_tolerance(Method m, double tol);

// Formal order of accuracy (global error ∝ dt^order).
int formal_order(Method m);

}  // namespace gp
