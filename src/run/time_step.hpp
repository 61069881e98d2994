// Automatic time step from the stiffest contact.
//
// Velocity Verlet is stable for ω_max dt < 2; its phase error per period of a
// mode of frequency ω is (ω dt)²/24. ω_max is bounded by Gershgorin's theorem
// on the stiffness matrix, ω_max² ≤ max_i 2 Σ_c ‖K_c‖ / m_i (tight for a
// chain: 2 sqrt(k/m)), using each contact's stiffness in the ground state and,
// for the impact, the compression the kick causes: ½ m v² = a δ_imp^n added
// to the surface overlaps. auto dt = sqrt(24 · tolerance) / ω_max.
#pragma once

#include "model/column.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace gp {

TimeStepChoice choose_time_step(const ColumnModel& m, const Scene& s);

}  // namespace gp
