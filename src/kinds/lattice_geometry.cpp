// Where a lattice's grains are (2D rows, 3D layers alike): distances between ground-state centres, with the
// periodic images across the box resolved, so an inclusion or a sensor near the box's edge wraps as the
// column does. Heights are the ground state's (rows are √3/2 r_c apart less the compaction), so an
// inclusion of radius r is round in space, not in row counts.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "kinds/column_kind.hpp"
#include "model/column.hpp"

namespace gp {

namespace {

double periodic(double d, double box) { return box > 0 ? d - box * std::round(d / box) : d; }

// Squared distance of grain i from (x, y, z) across the periodic box.
double distance2(const ColumnModel& m, std::size_t i, double x, double y, double z) {
  const double dx = periodic(m.x0[i] - x, m.box_width);
  const double dy = m.y0.empty() ? 0.0 : periodic(m.y0[i] - y, m.box_breadth);
  const double dz = m.z0[i] - z;
  return dx * dx + dy * dy + dz * dz;
}

// Grains of [first, last) by distance from the point, nearest first (ties: lower index first).
std::vector<int> by_distance(const ColumnModel& m, std::size_t first, std::size_t last, double x, double y, double z) {
  std::vector<int> out(last - first);
  std::iota(out.begin(), out.end(), int(first));
  std::stable_sort(out.begin(), out.end(),
                   [&](int a, int b) { return distance2(m, a, x, y, z) < distance2(m, b, x, y, z); });
  return out;
}

}  // namespace

std::vector<int> lattice_grains_within(const ColumnModel& m, int depth, double x, double y, int radius) {
  const std::size_t L = m.layer_size(), row = m.row_of_depth(depth);
  // Centred on the grain nearest the point (alternate rows are offset by half a grain, so the middle of
  // a row may fall between two): the inclusion then holds whole shells of the lattice around a grain.
  const int centre = by_distance(m, row * L, row * L + L, x, y, m.z0[row * L]).front();
  if (radius == 0) return {centre};
  x = m.x0[centre], y = m.y0.empty() ? 0.0 : m.y0[centre];
  const double z = m.z0[centre];
  // Layers are at least (√3/2 − compaction) r_c apart; 1.25 r rows above and below cover the sphere.
  const int reach = int(std::ceil(1.25 * radius)) + 1;
  const std::size_t lo = std::max(0, int(row) - reach), hi = std::min(m.rows, int(row) + reach + 1);
  std::vector<int> out;
  for (int i : by_distance(m, lo * L, hi * L, x, y, z))
    if (distance2(m, i, x, y, z) <= double(radius) * radius * (1 + 1e-12)) out.push_back(i);
  return out;
}

std::vector<int> lattice_grains_near(const ColumnModel& m, int depth, double x, double y, int count) {
  const std::size_t L = m.layer_size(), row = m.row_of_depth(depth);
  std::vector<int> out = by_distance(m, row * L, row * L + L, x, y, m.z0[row * L]);
  if (count > 0 && std::size_t(count) < out.size()) out.resize(count);
  return out;
}

}  // namespace gp
