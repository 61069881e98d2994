// Energy bookkeeping relative to the ground state.
//
// The column's total energy is huge next to a weak pulse's, so everything is
// measured as a change from the prepared state: contact ΔV = Σ [V(δ) − V(δ0)],
// gravity ΔG = Σ m g u_z, and their sum computed in the cancellation-free form
// Σ_c [V(δ) − V(δ0) + f0 n̂0·(u_b − u_a)], which equals ΔV + ΔG when the ground
// state balances exactly and is the potential of the forces actually integrated.
#pragma once

#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

EnergySample measure_energy(const ColumnModel& m, const ColumnState& s);

// Largest overlap over all contacts in rows >= from_row (NaN propagates).
double max_overlap(const ColumnModel& m, const ColumnState& s, int from_row);

}  // namespace gp
