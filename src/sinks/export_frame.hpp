// One stored snapshot as the field's file formats want it (sinks/export_*.hpp): every grain present
// (voids left out) with its position and velocity in three components x, y, z whatever the column's
// dimension (the components it does not move are 0), its kinetic energy and the net contact force
// on it, and every contact with its force. Built from the stored state with the column's own
// contact geometry and force law (observers/snapshot.hpp), not a re-derivation.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/column.hpp"
#include "observers/snapshot.hpp"

namespace gp {

struct ExportFrame {
  int dimension = 1;
  double time = 0.0;
  std::int64_t step = 0;
  // The box: x periodic with side box_x from 2D, y periodic with side box_y in 3D; z open (from the
  // bottom grain's centre − r_c/2 to the column's height r_c · rows), the box H5MD's edges name.
  double box_x = 0.0, box_y = 0.0, z_lo = 0.0, z_hi = 0.0;
  double r_c = 1.0;

  // Per grain present, in the column's order (row by row from the bottom).
  std::vector<std::int64_t> id;      // the grain's index in the column + 1 (stable across frames)
  std::vector<std::array<double, 3>> position, velocity, contact_force;  // contact_force: Σ of its contacts' forces on it
  std::vector<double> mass, kinetic_energy;  // ½ m |v|²
  std::vector<std::uint8_t> fixed;           // 1: the fixed bottom row

  // Per contact: the rows (into the per-grain arrays) of grains a and b, its force magnitude and
  // that minus its static force, and where its ends are (b's end at a + the current bond vector, so
  // a contact across the periodic side is drawn as the short bond, not across the box).
  std::vector<std::int32_t> a, b;
  std::vector<double> force, force_dynamic;
  std::vector<std::array<double, 3>> end_a, end_b;

  std::size_t grains() const { return id.size(); }
  std::size_t contacts() const { return a.size(); }
};

// The frame of state s of column m; snap is make_snapshot(m, s, true) (it holds the contact forces).
ExportFrame make_export_frame(const ColumnModel& m, const ColumnState& s, const ColumnSnapshot& snap);

// Which stored snapshots --times asks for: for each requested time the index of the nearest stored
// one (in the order given, duplicates kept once); all of them when times is empty. A time outside
// [first, last] stored is refused with a message naming the flag and the stored range.
std::vector<std::size_t> select_snapshots(const std::vector<double>& stored_times, const std::vector<double>& times,
                                          const std::string& flag = "--times");

}  // namespace gp
