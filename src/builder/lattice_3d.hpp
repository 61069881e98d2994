// 3D column geometry: triangular layers stacked fcc (ABC) or hcp (ABAB), periodic in x and y,
// in its exact gravitationally compacted ground state, and its closed forms.
//
// Plain inputs and outputs (no Scene, no ColumnModel): the 3D column kind turns this into its
// model. Units as in physics.md: r_c is the contact distance (the grain diameter).
//
// Each grain rests in a hollow on three grains of the layer below, at horizontal distance
// r_c/√3, so sin θ = (r_c/√3)/(r_c − δ). The 3WB bonds between layers i and i+1 carry the
// weight of the layers above i, so per bond
//     a n δ_i^(n−1) cos θ_i = g m (H − 1 − i) / 3        (layers i = 0 … H−1, 0 the fixed bottom)
// and the layer spacing is h_i = sqrt((r_c − δ_i)² − r_c²/3). In-layer neighbours stay exactly
// r_c apart (touching, zero force).
//
// Depth convention (physics.md): the layer at depth z has z layers above it; the bonds *below*
// it carry z + 1 layers, the bonds *above* it (to the layer at depth z − 1) carry z. The closed
// forms here take the load in layers carried, i.e. c0_lattice_3d(z) is that of the bonds above
// the layer at depth z, as c0_pristine does in 1D and 2D.
#pragma once

#include <cstdint>
#include <vector>

#include "model/force_law.hpp"
#include "scene/scene.hpp"

namespace gp {

// Stacking (scene/scene.hpp): Fcc = ABC (each layer shifted by the same (r_c/2, r_c/(2√3)) as the
// last), Hcp = ABAB (shifted back and forth).

struct Lattice3DGeometry {
  int width = 0;    // W grains along x (≥ 3)
  int breadth = 0;  // B rows along y (even, ≥ 4)
  int layers = 0;   // H layers including the fixed bottom layer (≥ 2)
  Stacking stacking = Stacking::Fcc;
  double r_c = 1.0;
  double box_x = 0, box_y = 0;  // periodic box: W r_c × B (√3/2) r_c

  // Per grain, grain = layer·(W·B) + row·W + col, layer 0 at the bottom (fixed). Absolute
  // ground-state positions, x and y in [0, box); z of layer i+1 is z of layer i plus h_i.
  std::vector<double> x0, y0, z0;

  // Per layer pair (i, i+1), size H − 1: the overlap of its bonds and the layer spacing h_i.
  std::vector<double> layer_delta, layer_h;

  // Contacts, fixed topology: each grain above the bottom layer with its three in-layer
  // neighbours at +x, +a2 and +a2 − x (so every in-layer pair once), then the 3WB bonds from
  // the layer to the one above. b is above a, or a's in-layer neighbour. Sorted by the layer
  // of a; contact_layer_begin[layer] is the first contact whose a lies in that layer (size H + 1).
  std::vector<std::int32_t> ca, cb;
  std::vector<double> d0x, d0y, d0z;  // ground-state bond vector x_b − x_a, periodic image resolved
  std::vector<double> r0;             // |d0|: r_c − δ for bonds between layers, r_c in a layer
  std::vector<double> delta0;         // overlap r_c − r0: the solved δ_i, 0 in a layer (touching, no force)
  std::vector<std::int32_t> contact_layer_begin;

  std::size_t grain_count() const { return x0.size(); }
  std::size_t contact_count() const { return ca.size(); }
};

// Exact ground state of a pristine column (every grain of mass m, gravity g along −z).
// Throws std::invalid_argument naming the key (column.width, column.breadth, column.grains)
// for W < 3, B odd or < 4, H < 2, and for a column whose bottom bonds would carry more than
// lattice3d_max_bond_load(): then no ground state exists.
Lattice3DGeometry build_lattice_3d(int W, int B, int H, Stacking st, const ContactLaw& law, double g, double m,
                                   double r_c = 1.0);

// Overlap of a bond whose vertical load component is T: the root of a n δ^(n−1) cos θ(δ) = T
// below the capacity peak (Newton on the log form, as lattice_overlap_for_load in 2D). 0 for
// T ≤ 0; throws std::invalid_argument for T > lattice3d_max_bond_load().
double lattice3d_overlap_for_load(const ContactLaw& law, double T, double r_c = 1.0);

// Largest vertical load one bond can carry: the peak of a n δ^(n−1) cos θ(δ), which falls to
// zero at the geometric limit r_c − δ = r_c/√3 (the layers flatten into each other).
double lattice3d_max_bond_load(const ContactLaw& law, double r_c = 1.0);

// Long-wavelength speed of a plane wave (whole layers moving vertically) at depth z, in layers
// per unit time: c0 = sqrt(K/m) with K = 3 (k cos²θ − (f/r) sin²θ) per grain, for bonds
// carrying z grains per lattice column (the bonds above the layer at depth z, see the top).
// Multiply by h for distance per time.
double c0_lattice_3d(const ContactLaw& law, double g, double m, double depth, double r_c = 1.0);

}  // namespace gp
