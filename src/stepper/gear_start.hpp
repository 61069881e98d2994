// Starting Gear's predictor–corrector: the Nordsieck vector (u, v, a, b) needs
// the jerk b = da/dt at t = 0 as well as a. Starting from b = 0 (the
// textbook default, right only for a system at rest) is wrong wherever the
// kick moves grains: the first predictor step then carries a velocity error
// dt²/2·b that never decays, and Gear's global error falls to second order
// (measured: arrival-time and energy errors ∝ dt², docs/numerics.md).
// b is computed here by a central difference of the accelerations along the
// velocities, b ≈ [a(u + h v) − a(u − h v)] / 2h, with h = 1e-4 dt: its
// truncation error is O((ω h)²) ~ 1e-10 and its round-off ~1e-12 relative.
#pragma once

#include "model/column.hpp"

namespace gp {

class Stepper;

// Fills s.bz (and s.bx in 2D); s.az/s.ax must hold the accelerations of s, and are left unchanged.
void initialise_gear_jerk(Stepper& st, ColumnState& s);

}  // namespace gp
