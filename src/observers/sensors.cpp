#include "observers/sensors.hpp"

#include <cmath>

#include "kinds/column_kind.hpp"

namespace gp {

SensorRecorder::SensorRecorder(const ColumnModel& m, const std::vector<SensorDef>& sensors, std::int64_t every)
    : m_(m), every_(std::max<std::int64_t>(1, every)) {
  const ColumnKind& kind = column_kind(m.dimension);
  const std::size_t L = m.layer_size();
  for (const SensorDef& d : sensors) {
    SensorTrace t;
    t.def = d;
    t.x = d.x.value_or(0.5 * m.box_width), t.y = d.y.value_or(0.5 * m.box_breadth);
    for (int g : kind.grains_near(m, int(d.depth), t.x, t.y, d.width))
      if (m.present[g]) t.grains.push_back(g);
    std::vector<int> below;
    for (int g : t.grains)
      for (std::size_t c = 0; c < m.contact_count(); ++c)
        if (m.cb[c] == g && std::size_t(m.ca[c]) / L + 1 == std::size_t(g) / L) below.push_back(int(c));
    traces_.push_back(std::move(t));
    below_.push_back(std::move(below));
  }
}

void SensorRecorder::sample(const ColumnState& s) {
  if (s.step % every_ != 0) return;
  for (std::size_t k = 0; k < traces_.size(); ++k) {
    SensorTrace& t = traces_[k];
    if (!t.step.empty() && t.step.back() == s.step) continue;
    double v = 0.0, f = 0.0;
    for (int g : t.grains) v += s.vz[g];
    for (int c : below_[k]) {
      // Vertical component F(δ) b_z / |b| of the bond now, less the same at rest.
      const int a = m_.ca[c], b = m_.cb[c];
      const double d = contact_overlap(m_, s, c), bz = m_.d0z[c] + s.uz[b] - s.uz[a];
      f += m_.law.force(d) * bz / (m_.r_c - d) - m_.law.force(m_.delta0[c]) * m_.d0z[c] / m_.r0[c];
    }
    const double n = t.grains.empty() ? 1.0 : double(t.grains.size());
    t.step.push_back(s.step);
    t.time.push_back(s.time);
    t.velocity.push_back(v / n);
    t.force.push_back(f / n);
  }
}

}  // namespace gp
