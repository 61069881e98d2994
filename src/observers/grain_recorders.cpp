#include "observers/grain_recorders.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace gp {

VelocityRecorder::VelocityRecorder(const ColumnModel& m, const std::vector<double>& depths, double dt, int every)
    : every_(std::max(1, every)) {
  for (double z : depths) {
    const int d = int(std::lround(z));
    if (d < 0 || d > m.rows - 2) continue;  // the fixed bottom row never moves
    VelocityTrace t;
    t.depth = d;
    t.grain = m.row_of_depth(d) * m.layer_size();
    t.interval = dt * every_;
    traces_.push_back(std::move(t));
  }
}

void VelocityRecorder::sample(const ColumnState& s) {
  if (s.step % every_ != 0) return;
  for (auto& t : traces_) t.vz.push_back(s.vz[t.grain]);
}

void VelocityRecorder::restore(const std::vector<VelocityTrace>& traces) {
  bool same = traces.size() == traces_.size();
  for (std::size_t k = 0; same && k < traces.size(); ++k)
    same = traces[k].depth == traces_[k].depth && traces[k].grain == traces_[k].grain &&
           traces[k].interval == traces_[k].interval;
  if (!same)
    throw std::runtime_error(fmt::format(
        "the checkpoint holds {} velocity traces that are not the {} of analysis.spectra_depths (written by an older "
        "grainpulse?); run the scene again from the start",
        traces.size(), traces_.size()));
  traces_ = traces;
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

void KineticProfileRecorder::restore(const std::vector<KineticProfile>& profiles, const ColumnState& s) {
  // sample() runs after every step, so by step k ≥ 1 every requested time ≤ s.time is recorded.
  const auto due = s.step == 0 ? 0 : std::size_t(std::upper_bound(times_.begin(), times_.end(), s.time) - times_.begin());
  bool same = profiles.size() == due;
  for (std::size_t k = 0; same && k < profiles.size(); ++k) same = profiles[k].requested_time == times_[k];
  if (!same)
    throw std::runtime_error(fmt::format(
        "the checkpoint holds {} kinetic-energy profiles where analysis.ke_profile_times asks for {} by t = {:g} "
        "(written by an older grainpulse?); run the scene again from the start",
        profiles.size(), due, s.time));
  profiles_ = profiles;
  next_ = profiles.size();
}

std::vector<double> kinetic_energy_by_depth(const ColumnModel& m, const ColumnState& s) {
  std::vector<double> ke(m.rows, 0.0);
  for (int r = 0; r < m.rows; ++r) {
    double sum = 0.0;
    int n = 0;
    for (int j = 0; j < m.layer_size(); ++j) {
      const std::size_t i = std::size_t(r) * m.layer_size() + j;
      if (!m.present[i]) continue;
      sum += 0.5 * m.mass[i] * speed2(s, i);
      ++n;
    }
    ke[m.depth_of_row(r)] = n ? sum / n : 0.0;
  }
  return ke;
}

}  // namespace gp
