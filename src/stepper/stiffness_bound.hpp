// Upper bound on the column's highest normal-mode frequency (Gershgorin).
//
// For the stiffness matrix K of the contact network, ω_max² ≤ max_i 2 Σ_c ‖K_c‖ / m_i
// over the contacts c of grain i, with ‖K_c‖ = max(k(δ), f(δ)/r) (normal stiffness,
// and the transverse stiffness of a pre-stressed bond). The bound is tight for a
// uniform chain (2 sqrt(k/m), where Verlet's limit ω dt < 2 is exactly the chain's).
#pragma once

#include <functional>
#include <span>

#include "model/column.hpp"

namespace gp {

struct StiffnessBound {
  double omega_max = 0;  // Gershgorin bound
  double k_max = 0;      // stiffest contact (normal stiffness)
  double overlap_at_k_max = 0;
  int row_at_k_max = -1;  // row of the upper grain of that contact
};

// Bound for overlaps given per contact by overlap(c) (contacts whose upper grain is in rows >= from_row).
StiffnessBound stiffness_bound(const ColumnModel& m, const std::function<double(std::size_t)>& overlap, int from_row = 0);

// The same for overlaps[c] (indexed by contact, as observers/energy.hpp's contact_overlaps fills them).
StiffnessBound stiffness_bound(const ColumnModel& m, std::span<const double> overlaps, int from_row);

// Bound for the current state (the runtime check: is dt still inside the stability limit?).
StiffnessBound stiffness_bound(const ColumnModel& m, const ColumnState& s);

}  // namespace gp
