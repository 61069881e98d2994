// The 1D chain: grains stacked vertically, each resting on one below. The sum
// rule a n δ^(n−1) = (weight above) fixes every overlap for any masses, so mass
// defects keep an exact ground state; a removed grain would drop the chain above
// it, so a chain holds no voids.
#include <limits>

#include "builder/ground_state.hpp"
#include "kinds/column_kind.hpp"
#include "model/column.hpp"

namespace gp {

extern const ColumnKind kChainKind = [] {
  ColumnKind k;
  k.dimension = 1;
  k.name = "1D chain";
  k.layer = "grain";
  k.bonds_below = 1;
  k.moves_sideways = false;
  k.holds_voids = false;
  k.exact_with_mass_defects = true;
  k.max_frequency_factor = 2.0;
  k.overlap_for_load = [](const ContactLaw& law, double load) { return law.overlap_for_force(load); };
  k.max_load = [](const ContactLaw&) { return std::numeric_limits<double>::infinity(); };
  k.plane_wave_stiffness = [](const ContactLaw& law, double d) { return law.stiffness(d); };
  k.grains_per_layer = [](const ColumnDef&) { return 1; };
  k.build_pristine = [](const Scene& s) { return build_chain_1d(s); };
  k.build_with_defects = [](const Scene& s, const std::vector<double>& masses, const std::vector<int>&) {
    return build_chain_1d(s, masses);
  };
  // A chain's inclusion is the grains depth − radius … depth + radius (by index: the compaction shortens the
  // spacing, and an inclusion of radius r is 2r + 1 grains at any depth); a layer is one grain.
  k.grains_within = [](const ColumnModel& m, int depth, double, double, int radius) {
    std::vector<int> out;
    for (int d = 0; d <= radius; ++d)
      for (int z : {depth - d, depth + d}) {
        if (z >= 0 && z < m.rows) out.push_back(m.row_of_depth(z));
        if (d == 0) break;
      }
    return out;
  };
  k.grains_near = [](const ColumnModel& m, int depth, double, double, int) { return std::vector<int>{m.row_of_depth(depth)}; };
  return k;
}();

}  // namespace gp
