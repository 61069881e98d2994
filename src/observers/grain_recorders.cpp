#include "observers/grain_recorders.hpp"

#include <algorithm>
#include <cmath>

namespace gp {

VelocityRecorder::VelocityRecorder(const ColumnModel& m, const std::vector<double>& depths, double dt, int every)
    : every_(std::max(1, every)) {
  for (double z : depths) {
    const int d = int(std::lround(z));
    if (d < 0 || d > m.rows - 2) continue;  // the fixed bottom row never moves
    VelocityTrace t;
    t.depth = d;
    t.grain = m.row_of_depth(d) * m.width;
    t.interval = dt * every_;
    traces_.push_back(std::move(t));
  }
}

void VelocityRecorder::sample(const ColumnState& s) {
  if (s.step % every_ != 0) return;
  for (auto& t : traces_) t.vz.push_back(s.vz[t.grain]);
}

KineticProfileRecorder::KineticProfileRecorder(const ColumnModel& m, std::vector<double> times)
    : m_(m), times_(std::move(times)) {
  std::sort(times_.begin(), times_.end());
}

void KineticProfileRecorder::sample(const ColumnState& s) {
  while (next_ < times_.size() && s.time >= times_[next_]) {
    profiles_.push_back({times_[next_], s.time, kinetic_energy_by_depth(m_, s)});
    ++next_;
  }
}

std::vector<double> kinetic_energy_by_depth(const ColumnModel& m, const ColumnState& s) {
  std::vector<double> ke(m.rows, 0.0);
  for (int r = 0; r < m.rows; ++r) {
    double sum = 0.0;
    int n = 0;
    for (int j = 0; j < m.width; ++j) {
      const std::size_t i = std::size_t(r) * m.width + j;
      if (!m.present[i]) continue;
      double v2 = s.vz[i] * s.vz[i];
      if (m.dimension == 2) v2 += s.vx[i] * s.vx[i];
      sum += 0.5 * m.mass[i] * v2;
      ++n;
    }
    ke[m.depth_of_row(r)] = n ? sum / n : 0.0;
  }
  return ke;
}

}  // namespace gp
