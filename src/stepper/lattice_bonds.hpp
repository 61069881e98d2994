// The 2D column's contacts rearranged by the lattice's structure, for the row kernel.
//
// Every grain (r, j) of row r ≥ 1 owns three bonds, stored at its own index:
//   DL  to the lower-left grain it rests on   (ground-state bond x-offset +r_c/2),
//   DR  to the lower-right grain              (−r_c/2),
//   E   to its right neighbour in the row     (+r_c, periodic: j = W−1 → 0).
// Which lower grains those are depends on the row's parity (odd rows sit half a
// grain to the right): DL is (r−1, j) on odd rows and (r−1, j−1) on even rows,
// DR is (r−1, j+1) on odd rows and (r−1, j) on even rows, with j±1 wrapped.
//
// A row whose 3W bonds all exist and share the same ground-state geometry
// (every row of a pristine column) is "uniform": its constants are stored
// once. Other rows (voids, relaxed ground states) keep per-bond constants and
// an alive mask for contacts the model does not have. A model whose contacts do
// not fit this pattern at all is reported as unusable; the stepper then falls
// back to the general contact-list kernel.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/column.hpp"

namespace gp::kernel {

enum BondKind : int { kDL = 0, kDR = 1, kE = 2 };

// Ground-state constants of one bond, as the contact-list kernel uses them.
struct BondConst {
  double d0x = 1.0, d0z = 0.0;  // ground-state vector from a to b
  double r0 = 1.0;              // its length, reference for the overlap
  double delta0 = 0.0;          // ground-state overlap
  double f0x = 0.0, f0z = 0.0;  // static force on b
};

// Per-bond constants of the irregular rows, SoA; index = offset of the row + j.
struct BondArrays {
  std::vector<double> d0x, d0z, r0, delta0, f0x, f0z;
  std::vector<double> alive;  // 1: the contact exists; 0: no contact (force forced to +0)
  void resize(std::size_t n);
};

struct LatticeBonds {
  bool usable = false;
  std::string why_not;  // reason when !usable (for messages and tests)
  int width = 0, rows = 0;
  // Per row: −1 if uniform (constants in uniform[row][kind]), else the offset of
  // the row's bonds in irregular[kind].
  std::vector<std::int64_t> row_offset;
  std::vector<std::array<BondConst, 3>> uniform;
  std::array<BondArrays, 3> irregular;
  int uniform_rows = 0, irregular_rows = 0;
};

// Classifies the model's contacts into lattice bonds (2D models only).
LatticeBonds build_lattice_bonds(const ColumnModel& m);

}  // namespace gp::kernel
