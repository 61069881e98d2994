// The column: a fixed model (built once) and a dynamic state (advanced by step()).
//
// Grains are stored as structure of arrays, layer by layer: grain =
// row · layer_size() + index within the layer, row 0 at the bottom (fixed), row
// rows−1 at the surface (depth 0). A layer is one grain in 1D, W grains in 2D and
// W × B grains (index = y_row · W + col) in 3D. Vectors have the components the
// kind moves: z always, x from 2D, y from 3D; the others stay empty. Positions are kept as *displacements from the ground state*:
// a weak pulse moves grains by ~1e-6 while their heights reach 1e4, and the
// displacement form keeps those motions (and the ground state's force
// balance) at full precision.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <span>
#include <vector>

#include "model/force_law.hpp"

namespace gp {

// Per-grain arrays the step kernels stream through start on a cache line: the 2D
// kernel moves a row of eight doubles as one 64-byte vector, and on an arbitrary
// 16-byte boundary every such load and store would straddle two lines (measured:
// ~40 % slower steps, varying with where malloc happened to put the arrays).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const { return true; }
};
using GrainArray = std::vector<double, CacheLineAllocator<double>>;

struct ColumnModel {
  int dimension = 1;
  int width = 1;   // grains per row along x (1 in 1D)
  int breadth = 1; // rows along y in a layer (3D; 1 below)
  int rows = 0;    // grains (1D), rows (2D) or layers (3D), including the fixed bottom
  double r_c = 1.0;
  double g = 0.01;
  ContactLaw law;

  // Per grain (size rows·width).
  std::vector<double> mass;
  GrainArray inv_mass;            // 0 for fixed grains and voids: they never move
  std::vector<std::uint8_t> present;  // 0 = void (removed grain); 1 = grain
  std::vector<double> x0, z0;     // ground-state position (x0 all zero in 1D)
  std::vector<double> y0;         // ground-state y (3D; empty below)
  double box_width = 1.0;         // periodic box width in x (2D: width·r_c)
  double box_breadth = 0.0;       // periodic box length in y (3D; 0 below)

  // Contacts, fixed topology. Grain b is above a (or to its right, in-row).
  // Sorted by the row of a, with contact_row_begin[row] the first contact whose a is in row.
  std::vector<std::int32_t> ca, cb;
  std::vector<double> d0x, d0z;   // ground-state bond vector x_b − x_a (periodic image resolved)
  std::vector<double> d0y;        // its y part (3D; empty below)
  std::vector<double> r0;         // |d0|
  std::vector<double> delta0;     // ground-state overlap r_c − r0 (may be ≤ 0: touching, no force)
  std::vector<double> f0;         // contact_force(delta0), evaluated by the same law as the kernel
  std::vector<double> f0x, f0z;   // static force vector on b, f0 d0/r0 as the kernels round it at rest (stepper/bond_force.hpp)
  std::vector<double> f0y;        // its y part (3D; empty below)
  std::vector<std::int32_t> contact_row_begin;  // size rows + 1

  // Net static force per grain left by a relaxed (not exact) ground state;
  // empty for the exact ground states (the integrated equations then have the
  // prepared state as their exact rest state; see builder/ground_state.hpp).
  GrainArray residual_fx, residual_fz;
  GrainArray residual_fy;         // 3D only

  std::size_t grain_count() const { return mass.size(); }
  int layer_size() const { return width * breadth; }  // grains per row/layer
  std::size_t contact_count() const { return ca.size(); }
  int depth_of_row(int row) const { return rows - 1 - row; }
  int row_of_depth(int depth) const { return rows - 1 - depth; }
  int free_grain_count() const;
};

struct ColumnState {
  double time = 0.0;
  std::int64_t step = 0;
  // Displacements, velocities and accelerations per grain (x parts empty in 1D, y parts below 3D).
  GrainArray ux, uz, vx, vz, ax, az;
  // Gear predictor–corrector: third time derivative of position (empty for other methods).
  GrainArray bx, bz;
  GrainArray uy, vy, ay, by;
  // Rows below active_from are exactly at rest in the ground state and are not integrated.
  int active_from = 1;
  // Adaptive integrators (dopri5): the controller's proposed substep, carried from one
  // interval to the next (0 = none yet). Part of the state so a checkpoint resumes exactly.
  double substep = 0.0;
};

// The state's per-grain arrays by name, declared once: checkpoints and the state hash read this
// list. The y arrays come last (a 1D/2D state hashes as it did before 3D existed).
struct StateArray {
  const char* name;
  GrainArray ColumnState::*member;
};
inline constexpr StateArray kStateArrays[] = {
    {"ux", &ColumnState::ux}, {"uz", &ColumnState::uz}, {"vx", &ColumnState::vx}, {"vz", &ColumnState::vz},
    {"ax", &ColumnState::ax}, {"az", &ColumnState::az}, {"bx", &ColumnState::bx}, {"bz", &ColumnState::bz},
    {"uy", &ColumnState::uy}, {"vy", &ColumnState::vy}, {"ay", &ColumnState::ay}, {"by", &ColumnState::by}};
inline constexpr std::size_t kStateArraysBefore3D = 8;  // hashed even when empty

// A state at rest in the ground state, sized for the model.
ColumnState make_rest_state(const ColumnModel& m);

// Current position of grain i.
inline double grain_z(const ColumnModel& m, const ColumnState& s, std::size_t i) { return m.z0[i] + s.uz[i]; }
inline double grain_x(const ColumnModel& m, const ColumnState& s, std::size_t i) {
  return s.ux.empty() ? 0.0 : m.x0[i] + s.ux[i];
}
inline double grain_y(const ColumnModel& m, const ColumnState& s, std::size_t i) {
  return s.uy.empty() ? 0.0 : m.y0[i] + s.uy[i];
}

// |v|² of grain i: vz² + vx² + vy², summed in that order (as before 3D, so 1D/2D bits are unchanged).
inline double speed2(const ColumnState& s, std::size_t i) {
  double v2 = s.vz[i] * s.vz[i];
  if (!s.vx.empty()) v2 += s.vx[i] * s.vx[i];
  if (!s.vy.empty()) v2 += s.vy[i] * s.vy[i];
  return v2;
}

// Overlap of contact c in the current state, computed without cancellation
// against the large ground-state geometry.
double contact_overlap(const ColumnModel& m, const ColumnState& s, std::size_t c);

// FNV-1a hash of the dynamic state's bits (time, step, displacements, velocities):
// equal hashes ⇔ bit-identical trajectories, as in Box2D's determinism test.
std::uint64_t state_hash(const ColumnState& s);

}  // namespace gp
