#include "kinds/column_kind.hpp"

#include <cmath>
#include <stdexcept>

namespace gp {

// Each kind's table lives in its own file; registering a kind is one line here.
extern const ColumnKind kChainKind;      // kinds/chain_1d.cpp
extern const ColumnKind kLattice2DKind;  // kinds/lattice_2d.cpp
extern const ColumnKind kLattice3DKind;  // kinds/lattice_3d.cpp

namespace {
const ColumnKind* const kKinds[] = {&kChainKind, &kLattice2DKind, &kLattice3DKind};
}  // namespace

std::span<const ColumnKind* const> column_kinds() { return kKinds; }

std::string known_dimensions() {
  std::string out;
  for (const ColumnKind* k : kKinds) out += (out.empty() ? "" : ", ") + std::to_string(k->dimension);
  return out;
}

const ColumnKind& column_kind(int dimension) {
  for (const ColumnKind* k : kKinds)
    if (k->dimension == dimension) return *k;
  throw std::invalid_argument("column.dimension = " + std::to_string(dimension) + " is no kind of column (known: " +
                              known_dimensions() + ")");
}

double c0_of_kind(const ColumnKind& kind, const ContactLaw& law, double g, double mass, double depth) {
  if (depth <= 0) return 0.0;
  const double d = kind.overlap_for_load(law, mass * g * depth);
  return std::sqrt(kind.plane_wave_stiffness(law, d) / mass);
}

}  // namespace gp
