// 2D lattice kernel: forces row by row with the lattice's fixed neighbour pattern.
//
// For each row r it computes the 3W bond forces of the row's grains (DL, DR, E;
// see lattice_bonds.hpp) into a small rolling buffer, then sums each grain's six
// bonds (its own DL, DR, the two in-row bonds, and the two bonds of the row
// above resting on it) in one fixed order, the order the contact-list kernel
// visits them in. Bond loops run over a whole row with the periodic neighbour
// supplied as a rotated copy of the row, so they vectorise without wrap
// arithmetic; the sums treat the wrap columns j = 0 and j = W−1 separately
// because their summation order differs.
//
// A range of rows depends only on the displacements of the rows it covers and
// the rows just below and above it, and each grain's sum is formed in the same
// order whatever the range: threads given disjoint row ranges produce the same
// bits as one thread doing everything.
#pragma once

#include <cstddef>
#include <vector>

#include "model/force_law.hpp"
#include "stepper/lattice_bonds.hpp"

namespace gp::kernel {

struct LatticeView {
  int width = 0, rows = 0;
  const LatticeBonds* bonds = nullptr;
  const double* inv_mass = nullptr;
  const double* residual_x = nullptr;  // nullptr for exact ground states
  const double* residual_z = nullptr;
  double *ux = nullptr, *uz = nullptr, *vx = nullptr, *vz = nullptr, *ax = nullptr, *az = nullptr;
};

// One thread's buffers: two rows of bond forces and the rotated neighbour rows.
struct LatticeScratch {
  explicit LatticeScratch(int width = 0);
  std::vector<double> buf;
  int width = 0;
};

// Verlet's first half, v += h·a and u += dt·v, for grains [begin, end).
void lattice_drift(const LatticeView& L, double h, double dt, std::size_t begin, std::size_t end);

// Accelerations of rows [r_begin, r_end), r_begin ≥ 1 (reads u of rows r_begin−1 … r_end).
// With kick, also v += h·a for the rows ≥ kick_from among them.
void lattice_accelerations(const LatticeView& L, const ContactLaw& law, LatticeScratch& s, int r_begin, int r_end,
                           bool kick, int kick_from, double h);

// A whole Verlet step in one pass over rows [r_begin, rows): rows ≥ lo are
// drifted just before their bonds are needed, then summed and kicked.
void lattice_verlet_fused(const LatticeView& L, const ContactLaw& law, LatticeScratch& s, int r_begin, int lo, double h,
                          double dt);

// Displacements of the rows just outside a part of the column (x then z, W each).
struct RowGhosts {
  const double* below = nullptr;  // row r_begin − 1; null: read it from L (it must not be drifted this step)
  const double* above = nullptr;  // row r_end; null: r_end is the top (rows)
};

// One thread's part of a team's Verlet step, fused like lattice_verlet_fused: rows
// [r_begin, r_end) are drifted (those ≥ lo), summed and kicked (those ≥ lo). The
// neighbouring rows belong to other threads, which drift them during the same pass,
// so their displacements after the drift come from ghosts, filled before the team
// starts by lattice_ghost_row. No thread waits for another within the step, and
// every row gets the arithmetic it gets on one thread.
void lattice_verlet_fused_part(const LatticeView& L, const ContactLaw& law, LatticeScratch& s, int r_begin, int r_end, int lo,
                               double h, double dt, const RowGhosts& ghosts);

// Row r's displacements as this step's drift leaves them (unchanged if r < lo), into out[0, 2W).
void lattice_ghost_row(const LatticeView& L, int r, int lo, double h, double dt, double* out);

}  // namespace gp::kernel
