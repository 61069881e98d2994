// Fourth-order symplectic integrator: Yoshida's (Forest–Ruth's) triple jump.
//
// Three velocity-Verlet (kick–drift–kick) substeps of lengths w1 dt, w0 dt,
// w1 dt with w1 = 1/(2 − 2^(1/3)) ≈ 1.3512 and w0 = 1 − 2 w1 ≈ −1.7024: the
// symmetric composition cancels Verlet's dt³ local error (Yoshida, Phys.
// Lett. A 150, 262, 1990). Each substep reuses the acceleration left by the
// previous one, so a step costs three force evaluations. Stability: ω dt <
// 1.5734 (stepper/mode_analysis.cpp), against Verlet's 2.
//
// The disturbance spreads at most one row per force evaluation, three per
// step; the stepper's four quiet rows at the edge of the active region keep
// the result bitwise identical to integrating every grain.
#pragma once

#include "model/column.hpp"

namespace gp {

class Stepper;

// One velocity-Verlet substep of length h on rows >= lo: v += h/2 a; u += h v; a = F(u)/m; v += h/2 a.
// Expects s.a* to hold the accelerations of the current displacements.
void kick_drift_kick(Stepper& st, ColumnState& s, int lo, double h);

// One Yoshida step of length dt on rows >= lo. Returns the number of force evaluations (3).
int yoshida4_step(Stepper& st, ColumnState& s, int lo, double dt);

}  // namespace gp
