// Damped relaxation of a column into a metastable rest state (paper Sec. II C).
//
// Newton's equations with an extra viscous force F = −b(t) v: b is held at b0
// until the largest net force is negligible, then decays linearly to zero.
// Damping alone relaxes every mode at best at the rate of the slowest, and a
// tall column's slowest modes are its whole rows moving together (the column
// compacting, or shearing sideways: ω ≈ π c / 2H): measured for W = 8,
// H = 1000, ε = 12.5 %, the net force took t ≈ 2200 to fall to 1e-9 with the
// best constant b. So every row_correction_every time units the row modes
// are solved for directly (a Newton step in the space of rigid row
// translations, block-tridiagonal) and the grains are stopped; damping then
// only has the local modes left, and the same column settles to the
// round-off floor (~1e-12) by t ≈ 90. A full Newton step was tried and fails:
// frictionless arches over voids are nearly floppy, held only by touching
// in-row contacts whose stiffness vanishes, and full steps overshoot 100×.
// The relaxed positions become the model's reference ("rebasing"): bond
// vectors, overlaps and f0 are recomputed there, and the small net force left
// is stored in residual_fx/fz. Finally the column runs undamped for a while
// from rest: the kinetic energy it picks up is the residual granular
// temperature the paper checks ("does not rise significantly after the
// viscous damping is turned off").
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "model/column.hpp"

namespace gp {

struct RelaxationSchedule {
  double dt = 0.0;          // time step; 0 = 0.5 × the Verlet stability limit of the static column
  double b0 = 2.0;          // damping rate while held (1 / time)
  double row_correction_every = 2.5;  // time between row-rigid Newton corrections (0 = none)
  double force_tol = 1e-9;  // hold b0 until max |net force| < force_tol × max contact force
  double max_time = 3000.0; // give up if not converged by then (the column does not settle)
  double ramp_time = 20.0;  // then b decays linearly b0 → 0 over this time
  double watch_time = 20.0; // undamped watch from rest on the rebased model
  double reorganise_limit = 0.25;  // a bond length changing by more than this (r_c) = reorganised
};

struct RelaxationReport {
  double dt = 0, b0 = 0, hold_time = 0, ramp_time = 0, watch_time = 0;
  std::int64_t steps = 0;
  bool converged = false;         // net force fell below force_tol before max_time
  double force_after_damping = 0; // max |net force| / max contact force when b reached 0
  int row_corrections = 0;
  double ke_peak = 0;             // largest kinetic energy while relaxing
  double ke_at_damping_off = 0;   // kinetic energy when b reached 0 (the rebased column starts at rest)
  double ke_watch_max = 0;        // largest kinetic energy in the undamped watch: the residual KE
  double force_before = 0;        // max |net force| / max contact force before relaxing
  double force_residual = 0;      // the same on the rebased reference
  double max_bond_change = 0;     // largest |Δ bond length| while relaxing (units of r_c)
  double min_void_gap = 1e300;    // smallest distance − r_c between unbonded grains around a void
  bool void_closed = false;       // two unbonded grains around a void came into contact
  bool reorganised = false;       // a bond changed length by more than reorganise_limit
  std::string summary() const;
};

// Pairs of grains that are not bonded but could meet if a void closes.
using GrainPairs = std::vector<std::pair<int, int>>;

// Relaxes m in place (its residual_fx/fz must hold the net static force of
// its current reference) and rebases it on the relaxed state. Stops early,
// with void_closed or reorganised set, when the column collapses.
RelaxationReport relax_column(ColumnModel& m, const GrainPairs& void_pairs, const RelaxationSchedule& schedule);

// Net static force (contacts f0 + gravity) on every free grain, into residual_fx/fz.
void store_static_imbalance(ColumnModel& m);
// max |residual| / max |f0|.
double relative_imbalance(const ColumnModel& m);

// Makes the current state the model's reference: positions, bond vectors,
// overlaps (computed without cancellation), f0 from the kernel's law, residual.
void rebase_on_state(ColumnModel& m, const ColumnState& s);

}  // namespace gp
