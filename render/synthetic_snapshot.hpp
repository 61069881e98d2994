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

}  // namespace gp::render
