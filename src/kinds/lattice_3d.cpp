// The 3D column: triangular layers stacked fcc (ABC) or hcp (ABAB), periodic in x
// and y. Each grain rests in a hollow on three grains of the layer below, at angle θ
// from the vertical with sin θ = (r_c/√3)/(r_c − δ), and touches its six in-layer
// neighbours at zero force (builder/lattice_3d.hpp builds the exact ground state).
//
// Voids and mass defects are prepared as in 2D: a layer-wise guess, then the damped
// relaxation. The kind is stepped by the layer kernel (stepper/layer_kernel.hpp; the
// contact-list kernel where its pattern does not fit) with the fixed-step
// integrators and drawn cut open (render/); the scene parser refuses the rest by name.
#include <cmath>

#include "builder/defects.hpp"
#include "builder/ground_state.hpp"
#include "builder/lattice_3d.hpp"
#include "kinds/column_kind.hpp"

namespace gp {

namespace {

ColumnModel build_pristine_3d(const Scene& s) {
  const auto& c = s.column;
  const ContactLaw law = s.physics.law();
  Lattice3DGeometry geo = build_lattice_3d(c.width, c.breadth, c.grains, c.stacking, law, s.physics.g, s.physics.mass);
  ColumnModel m;
  m.dimension = 3;
  m.width = geo.width;
  m.breadth = geo.breadth;
  m.rows = geo.layers;
  m.r_c = geo.r_c;
  m.g = s.physics.g;
  m.law = law;
  m.box_width = geo.box_x;
  m.box_breadth = geo.box_y;
  const std::size_t N = geo.grain_count(), per_layer = std::size_t(m.layer_size());
  m.mass.assign(N, s.physics.mass);
  m.inv_mass.resize(N);
  for (std::size_t i = 0; i < N; ++i) m.inv_mass[i] = i < per_layer ? 0.0 : 1.0 / m.mass[i];
  m.present.assign(N, 1);
  m.x0 = std::move(geo.x0);
  m.y0 = std::move(geo.y0);
  m.z0 = std::move(geo.z0);
  m.ca = std::move(geo.ca);
  m.cb = std::move(geo.cb);
  m.d0x = std::move(geo.d0x);
  m.d0y = std::move(geo.d0y);
  m.d0z = std::move(geo.d0z);
  m.r0 = std::move(geo.r0);
  m.delta0 = std::move(geo.delta0);
  m.contact_row_begin = std::move(geo.contact_layer_begin);
  fill_static_forces(m);
  return m;
}

}  // namespace

extern const ColumnKind kLattice3DKind = [] {
  ColumnKind k;
  k.dimension = 3;
  k.name = "3D fcc/hcp lattice";
  k.layer = "layer";
  k.kernel = StepKernel::Layers;
  k.bonds_below = 3;
  k.moves_sideways = true;
  k.holds_voids = true;
  k.exact_with_mass_defects = false;
  k.max_frequency_factor = 3.0;
  k.drawn = true;
  k.methods = "verlet, gear3 or yoshida4 (the adaptive dopri5 handles 1D and 2D)";
  k.steps_with = [](Method m) { return m != Method::DormandPrince; };
  k.check_shape = [](const ColumnDef& c) -> std::optional<ShapeProblem> {
    if (c.width < 3)
      return ShapeProblem{"column.width", "must be ≥ 3 for a 3D column (got " + std::to_string(c.width) + ")"};
    if (c.breadth < 4 || c.breadth % 2 != 0)
      return ShapeProblem{"column.breadth", "must be even and ≥ 4 for a 3D column (odd rows do not close the periodic "
                                            "box; with 2 a grain touches the same neighbour twice) (got " +
                                                std::to_string(c.breadth) + ")"};
    return std::nullopt;
  };
  k.overlap_for_load = [](const ContactLaw& law, double load) { return lattice3d_overlap_for_load(law, load / 3.0); };
  k.max_load = [](const ContactLaw& law) { return 3.0 * lattice3d_max_bond_load(law); };
  // Per bond k cos²θ − (f/r) sin²θ, three bonds a grain; sin θ = (1/√3)/(1 − δ).
  k.plane_wave_stiffness = [](const ContactLaw& law, double d) {
    const double r = 1.0 - d, s = 1.0 / std::sqrt(3.0) / r, sin2 = s * s, cos2 = 1.0 - sin2;
    return 3.0 * (law.stiffness(d) * cos2 - law.force(d) / r * sin2);
  };
  k.grains_per_layer = [](const ColumnDef& c) { return c.width * c.breadth; };
  k.build_pristine = build_pristine_3d;
  k.bond_reach = 1.0 / std::sqrt(3.0);
  k.build_with_defects = build_layerwise;
  k.grains_within = lattice_grains_within;
  k.grains_near = lattice_grains_near;
  return k;
}();

}  // namespace gp
