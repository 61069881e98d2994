// 3D layer kernel: forces layer by layer with the close-packed neighbour pattern.
//
// For each layer L it computes the six bonds every grain owns (three down, three in
// the layer; see layer_bonds.hpp) into a rolling buffer of two layers, then sums each
// grain's twelve terms (its own six, the three in-layer bonds ending on it, the three
// bonds of the layer above resting on it) in the contact-list kernel's order. A row
// of W = 8 grains is one RowVec; a partner row is a lane rotation (a shuffle with the
// pattern's index vector), and the order's wrap lanes are selects.
//
// A range of layers depends only on the displacements of its layers and of the
// layers just below and above it, and each grain's sum is formed in the same order
// whatever the range: threads given disjoint layer ranges produce the same bits as
// one thread doing everything (lattice_kernel.hpp's row ranges, one dimension up).
#pragma once

#include <cstddef>

#include "model/column.hpp"
#include "model/force_law.hpp"
#include "stepper/layer_bonds.hpp"

namespace gp::kernel {

struct LayerView {
  int breadth = 0, layers = 0;
  const LayerBonds* bonds = nullptr;
  const double* inv_mass = nullptr;
  const double *residual_x = nullptr, *residual_y = nullptr, *residual_z = nullptr;  // nullptr for exact ground states
  double *ux = nullptr, *uy = nullptr, *uz = nullptr;
  double *vx = nullptr, *vy = nullptr, *vz = nullptr;
  double *ax = nullptr, *ay = nullptr, *az = nullptr;
};

// One thread's buffers: two layers of bond forces.
struct LayerScratch {
  explicit LayerScratch(int breadth = 0);
  GrainArray buf;
};

// Displacements of the layers just outside a part of the column (x, y, z; W·B each).
struct LayerGhosts {
  const double* below = nullptr;  // layer L_begin − 1; null: read it from V (it must not be drifted this step)
  const double* above = nullptr;  // layer L_end; null: L_end is the top (layers)
};

// Accelerations of layers [l_begin, l_end), l_begin ≥ 1 (reads u of layers l_begin−1 … l_end).
// With kick, also v += h·a for the layers ≥ kick_from among them.
void layer_accelerations(const LayerView& V, const ContactLaw& law, LayerScratch& s, int l_begin, int l_end, bool kick,
                         int kick_from, double h);

// One thread's part of a Verlet step in one pass: layers [l_begin, l_end) are drifted
// (those ≥ lo) just before their bonds are needed, then summed and kicked (those ≥ lo);
// the neighbouring layers come from ghosts (layer_ghost) when other threads own them.
void layer_verlet_fused_part(const LayerView& V, const ContactLaw& law, LayerScratch& s, int l_begin, int l_end, int lo,
                             double h, double dt, const LayerGhosts& ghosts);

// Layer L's displacements as this step's drift leaves them (unchanged if L < lo), into out[0, 3·W·B).
void layer_ghost(const LayerView& V, int L, int lo, double h, double dt, double* out);

}  // namespace gp::kernel
