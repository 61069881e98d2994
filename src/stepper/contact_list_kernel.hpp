// The general contact-list kernel: any topology, one contact at a time.
//
// This is the reference the lattice kernel is checked against bit for bit, and
// the fallback for 2D models whose contacts do not fit the lattice pattern
// (lattice_bonds.hpp), and the 3D kernel (with the y components). It accumulates straight into the grains' accelerations
// in contact order, so it runs on one thread.
#pragma once

#include "model/column.hpp"

namespace gp::kernel {

// Accelerations of the grains in rows ≥ row0 from the contacts whose grain a is
// in a row ≥ row0 (row0 ≥ 0; the rows below are left alone).
void contact_list_accelerations(const ColumnModel& m, ColumnState& s, int row0);

}  // namespace gp::kernel
