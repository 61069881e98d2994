// The 2D triangular lattice, periodic in x: each grain rests on two grains of the
// row below at angle θ from the vertical, sin θ = (r_c/2)/(r_c − δ), and touches
// its in-row neighbours at zero force. Compression flattens the rows, so the
// bonds' vertical capacity a n δ^(n−1) cos θ peaks before δ = r_c/2: beyond that
// load there is no ground state. Voids and mass defects break the per-row
// balance; the row-wise guess is relaxed (builder/defects.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "builder/defects.hpp"
#include "builder/ground_state.hpp"
#include "kinds/column_kind.hpp"
#include "scene/scene.hpp"

namespace gp {

// A closed form of this kind (declared in builder/ground_state.hpp, whose 2D builder uses it).
double lattice_overlap_for_load(const ContactLaw& law, double load, double r_c) {
  if (load <= 0) return 0.0;
  // Solve φ(δ) = (n−1) ln δ + ln cos θ(δ) − ln(T / (a n)) = 0, sin θ = (r_c/2)/(r_c − δ).
  const double n = law.n, target = std::log(load / (law.a * n));
  double d = std::exp(target / (n - 1.0)) / std::pow(std::sqrt(3.0) / 2.0, 1.0 / (n - 1.0));
  for (int it = 0; it < 100; ++it) {
    double r = r_c - d, s = 0.5 * r_c / r;
    if (!(s < 1.0)) throw std::domain_error("lattice overlap beyond the triangular lattice's limit");
    double cos2 = 1.0 - s * s;
    double phi = (n - 1.0) * std::log(d) + 0.5 * std::log(cos2) - target;
    double dphi = (n - 1.0) / d - s * s / (r * cos2);
    double step = phi / dphi;
    double next = d - step;
    if (next <= 0) next = 0.5 * d;
    if (std::fabs(next - d) <= 4e-17 * d) return next;
    d = next;
  }
  return d;
}

namespace {

// Vertical load one bond carries at overlap δ (r_c = 1).
double bond_capacity(const ContactLaw& law, double d) {
  const double sn = 0.5 / (1.0 - d);
  return law.a * law.n * std::pow(d, law.n - 1.0) * std::sqrt(std::max(0.0, 1.0 - sn * sn));
}

// Two bonds carry a grain: twice the single bond's peak capacity, found by golden-section
// search (the capacity is unimodal on (0, r_c/2)).
double max_grain_load(const ContactLaw& law) {
  double lo = 0.0, hi = 0.5;
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 200; ++i) {
    const double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    if (bond_capacity(law, x1) < bond_capacity(law, x2)) lo = x1;
    else hi = x2;
  }
  return 2.0 * bond_capacity(law, 0.5 * (lo + hi));
}

}  // namespace

extern const ColumnKind kLattice2DKind = [] {
  ColumnKind k;
  k.dimension = 2;
  k.name = "2D triangular lattice";
  k.layer = "row";
  k.kernel = StepKernel::Rows;
  k.bonds_below = 2;
  k.check_shape = [](const ColumnDef& c) -> std::optional<ShapeProblem> {
    if (c.width >= 3) return std::nullopt;
    return ShapeProblem{"column.width", "must be ≥ 3 for a 2D triangular lattice (got " + std::to_string(c.width) + ")"};
  };
  k.moves_sideways = true;
  k.holds_voids = true;
  k.exact_with_mass_defects = false;
  k.max_frequency_factor = 2.5;
  k.overlap_for_load = [](const ContactLaw& law, double load) { return lattice_overlap_for_load(law, load / 2.0); };
  k.max_load = max_grain_load;
  // Per bond k cos²θ − (f/r) sin²θ (the second term: softening by the pre-stress), two bonds a grain.
  k.plane_wave_stiffness = [](const ContactLaw& law, double d) {
    const double r = 1.0 - d, s = 0.5 / r, c2 = 1.0 - s * s;
    return 2.0 * (law.stiffness(d) * c2 - law.force(d) / r * s * s);
  };
  k.grains_per_layer = [](const ColumnDef& c) { return c.width; };
  k.build_pristine = [](const Scene& s) { return build_lattice_2d(s); };
  k.bond_reach = 0.5;
  k.build_with_defects = build_layerwise;
  k.grains_within = lattice_grains_within;
  k.grains_near = lattice_grains_near;
  return k;
}();

}  // namespace gp
