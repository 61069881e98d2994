// A snapshot: the plain, self-contained picture of the column at one time that
// everything downstream of the simulation reads (renderer, HDF5 snapshots, UI).
// It copies what a viewer needs and nothing of the stepper's internals, the way
// MuJoCo's mjvScene stands between mjData and the GL context.
#pragma once

#include <cstdint>
#include <vector>

namespace gp {

struct ColumnModel;
struct ColumnState;

struct ColumnSnapshot {
  int dimension = 1;
  int width = 1;          // grains per row along x (1 in 1D)
  int breadth = 1;        // rows along y in a layer (3D; 1 below)
  int rows = 0;           // grains (1D), rows (2D) or layers (3D); row 0 = bottom, rows−1 = surface
  double r_c = 1.0;       // grain diameter
  double box_width = 1.0; // periodic box width in x (2D)
  double box_breadth = 0.0; // periodic box length in y (3D)
  double pristine_mass = 1.0;
  double time = 0.0;

  // Per grain, index = row * width * breadth + y_row * width + col.
  std::vector<double> x, z;        // current centre positions
  std::vector<double> vx, vz;      // velocities (vx all zero in 1D)
  std::vector<double> y, vy;       // 3D only (empty below)
  std::vector<double> mass;
  std::vector<std::uint8_t> present;  // 0 = void

  // Per contact (grain indices a, b): current force magnitude, and that force
  // minus the contact's static ground-state force (positive = compressed beyond static).
  // The two force vectors are empty when the snapshot was taken without forces.
  std::vector<std::int32_t> ca, cb;
  std::vector<double> force_total, force_dynamic;
  // Ground-state bond vector of each contact (b − a), so periodic bonds can be drawn.
  std::vector<double> bond_dx, bond_dz;
  std::vector<double> bond_dy;     // 3D only

  // Pulse observables at this time (NaN when not known).
  double front_depth = 0.0;  // rows below the surface
  double c = 0.0;            // local pulse speed at speed_depth, rows per unit time (observers/speed_profile.hpp)
  double c0 = 0.0;           // analytic long-wave speed at speed_depth
  double speed_depth = 0.0;  // where c and c0 are read (0: not yet)
};

// Fills a snapshot from the model and state. Contact forces are recomputed from
// the positions only when asked for: a kinetic-energy movie never reads them,
// and they are most of a snapshot's cost on the stepping thread.
ColumnSnapshot make_snapshot(const ColumnModel& m, const ColumnState& s, bool with_forces = true);

}  // namespace gp
