// Time step: stability limit and the automatic choice, per integrator.
//
// ω_max is bounded by Gershgorin's theorem on the stiffness matrix
// (stepper/stiffness_bound.hpp), using each contact's ground-state overlap
// and, for the surface rows, the compression the kick causes: the first
// collision's relative kinetic energy ½ μ v² (μ = m/2) stored in one contact
// on top of its static compression (an upper bound on the pulse's overlaps).
//
// Stability: dt < L/ω_max, with L = 2 (Verlet), 1.5734 (Yoshida4), 1.4142
// (Gear3) from each method's amplification matrix (stepper/mode_analysis.hpp).
//
// integrator.tolerance = tol bounds the error of the *fastest* normal mode:
// auto dt is the largest dt at which that mode's one-step error, relative to
// the exact rotation and per radian of its phase, |λ − e^{iωdt}| / (ω dt), is
// ≤ tol (Verlet: (ω dt)²/24, the relative phase error; Gear also counts its
// damping). Every slower mode — the pulse's — is then more accurate still;
// docs/numerics.md reports what this means for arrival times and energy on
// the default scenes (Gear3 is capped at Verlet's dt: its linear-mode error
// understates its energy error on strong impacts). dopri5 has no fixed step: its dt is only the sampling
// interval (auto: ω_max dt = 0.5, which also caps its substeps), and tol is its
// controller's local error target (stepper/dopri5.hpp).
#pragma once

#include "model/column.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace gp {

// dopri5's auto sampling interval, ω_max dt (the precision study samples every run on this grid).
inline constexpr double kAdaptiveSamplingOmegaDt = 0.5;

TimeStepChoice choose_time_step(const ColumnModel& m, const Scene& s);

}  // namespace gp
