// Energy bookkeeping relative to the ground state.
//
// The column's total energy is huge next to a weak pulse's, so everything is
// measured as a change from the prepared state: contact ΔV = Σ [V(δ) − V(δ0)],
// gravity ΔG = Σ m g u_z, and their sum computed in the cancellation-free form
// Σ_c [V(δ) − V(δ0) + f0 n̂0·(u_b − u_a)], which equals ΔV + ΔG when the ground
// state balances exactly and is the potential of the forces actually integrated.
#pragma once

#include <span>
#include <vector>

#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

EnergySample measure_energy(const ColumnModel& m, const ColumnState& s);

// The same from overlaps computed beforehand (contact_overlaps), for a state whose
// rows below from_row are exactly at rest (they contribute exact zeros, so the sums
// over the rest equal the sums over the whole column).
EnergySample measure_energy(const ColumnModel& m, const ColumnState& s, int from_row, std::span<const double> overlaps);

// Overlaps of the contacts in rows >= from_row − 1 (contacts from contact_row_begin[from_row − 1] on),
// into out (sized for every contact; the others are left as they were). One pass per sample serves
// the energy, the overlap check and the stiffness bound, which would otherwise each recompute them.
void contact_overlaps(const ColumnModel& m, const ColumnState& s, int from_row, std::vector<double>& out);

// First contact of rows >= from_row − 1.
std::size_t first_contact_from(const ColumnModel& m, int from_row);

// Largest overlap over the contacts in rows >= from_row, from overlaps computed by
// contact_overlaps (NaN propagates).
double max_overlap(const ColumnModel& m, int from_row, std::span<const double> overlaps);

}  // namespace gp
