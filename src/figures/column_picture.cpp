#include "figures/column_picture.hpp"

#include <cmath>

namespace gp::figures {

plot::Panel column_picture(const ColumnModel& m, int rows, const std::function<plot::Colour(std::size_t)>& colour,
                           const std::string& title) {
  plot::Panel p;
  p.axes = false;
  p.equal_aspect = true;
  p.title = title;
  plot::Discs d;
  const int top = m.rows - 1;
  const double z_top = m.z0[std::size_t(top) * m.width];
  for (int r = top; r > top - rows && r >= 0; --r)
    for (int j = 0; j < m.width; ++j) {
      const std::size_t i = std::size_t(r) * m.width + j;
      double x = m.x0[i];
      // Periodic image in [−r_c/4, W − r_c/4): a lattice site at x = 0 that moved by −1e-9
      // must not jump to the far edge.
      x -= m.box_width * std::floor((x + 0.25 * m.r_c) / m.box_width);
      d.x.push_back(x);
      d.y.push_back(m.z0[i] - z_top);
      d.r.push_back(0.5 * m.r_c);
      d.fill.push_back(m.present[i] ? colour(i) : plot::Grey);
      d.outline_only.push_back(!m.present[i]);
    }
  p.discs.push_back(d);
  return p;
}

ColumnSnapshot rest_snapshot(const ColumnModel& m, double pristine_mass) {
  ColumnSnapshot s = make_snapshot(m, make_rest_state(m));
  s.pristine_mass = pristine_mass;  // the renderer rings grains of any other mass
  return s;
}

std::vector<double> relative_static_load(const ColumnModel& m) {
  std::vector<double> load(m.grain_count(), 0.0);
  for (std::size_t c = 0; c < m.contact_count(); ++c)
    if (m.cb[c] / m.width == m.ca[c] / m.width + 1) load[m.cb[c]] += m.f0[c];
  std::vector<double> rel(m.grain_count(), 1.0);
  for (int r = 1; r < m.rows; ++r) {
    double sum = 0;
    int n = 0;
    for (int j = 0; j < m.width; ++j) {
      const std::size_t i = std::size_t(r) * m.width + j;
      if (m.present[i]) sum += load[i], ++n;
    }
    const double mean = n ? sum / n : 0.0;
    for (int j = 0; j < m.width; ++j) {
      const std::size_t i = std::size_t(r) * m.width + j;
      rel[i] = mean > 0 ? load[i] / mean : 1.0;
    }
  }
  return rel;
}

}  // namespace gp::figures
