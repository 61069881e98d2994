// Hand-made snapshots with a pulse in them, for tests, the benchmark and demo
// pictures, so the renderer can be exercised without the simulation core.
#pragma once

#include <utility>
#include <vector>

#include "observers/snapshot.hpp"

namespace gp::render {

struct SyntheticColumn {
  int dimension = 2;
  int width = 8;          // grains per row (forced to 1 in 1D)
  int breadth = 4;        // 3D: rows along y in a layer (even, ≥ 4); ignored below 3D
  int rows = 2000;
  double g = 0.01, mass = 1.0;
  double pulse_depth = 500;  // depth of the velocity peak (rows); < 0: no pulse (static column)
  double pulse_width = 12;   // Gaussian σ in rows
  double pulse_speed = 0.01; // peak downward speed
  double time = 0;
  std::vector<int> voids;                      // grain indices removed
  std::vector<std::pair<int, double>> masses;  // grain index → mass
};

// Triangular lattice (2D, odd rows shifted by half a grain, periodic in x) or a
// vertical chain (1D), r_c = 1, static forces from the weight above, and a
// Gaussian downward velocity pulse with a decaying wake and matching dynamic
// forces (compression at the front, unloading behind it).
ColumnSnapshot synthetic_snapshot(const SyntheticColumn& spec);

// 3D: triangular layers (W × B, rows r_c √3/2 apart, odd rows shifted by half a grain)
// stacked fcc (layer k shifted by k·(r_c/2, r_c/(2√3)), k = layer mod 3) at the touching
// spacing r_c √(2/3), periodic in x and y; contacts are the pairs at distance r_c (six in a
// layer, three to the layer above), forces and the pulse as in 2D, with a small vy.
ColumnSnapshot synthetic_snapshot_3d(const SyntheticColumn& spec);

}  // namespace gp::render
