#include "run/checkpoint.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace gp {

namespace {

struct Fnv {
  // The state hash's start value, not FNV-1a's (model/column.cpp): checkpoints already written depend on it.
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& x) { bytes(&x, sizeof x); }
  template <class T, class A>
  void vec(const std::vector<T, A>& v) {
    value(std::uint64_t(v.size()));
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
};

}  // namespace

std::uint64_t model_hash(const ColumnModel& m, double dt) {
  Fnv f;
  f.value(m.dimension), f.value(m.width), f.value(m.rows), f.value(dt);
  f.vec(m.mass), f.vec(m.present), f.vec(m.x0), f.vec(m.z0), f.vec(m.delta0), f.vec(m.f0), f.vec(m.residual_fz);
  if (!m.y0.empty()) f.value(m.breadth), f.vec(m.y0);  // 3D only: 1D/2D hashes stay as they were
  return f.h;
}

std::uint64_t observer_hash(const std::vector<FrontSample>& track, const std::vector<EnergySample>& energies,
                            const std::vector<VelocityTrace>& traces, const std::vector<KineticProfile>& profiles) {
  Fnv f;
  f.value(std::uint64_t(track.size()));
  for (const auto& s : track) f.value(s.step), f.value(s.time), f.value(s.depth), f.value(s.row), f.value(s.speed), f.value(s.edge);
  f.value(std::uint64_t(energies.size()));
  for (const auto& e : energies)
    f.value(e.step), f.value(e.time), f.value(e.kinetic), f.value(e.contact), f.value(e.gravitational), f.value(e.total),
        f.value(e.sideways_kinetic);
  if (!traces.empty()) {
    f.value(std::uint64_t(traces.size()));
    for (const auto& t : traces) f.value(t.depth), f.value(t.grain), f.value(t.interval), f.vec(t.vz);
  }
  if (!profiles.empty()) {
    f.value(std::uint64_t(profiles.size()));
    for (const auto& p : profiles) f.value(p.requested_time), f.value(p.time), f.vec(p.ke_by_depth);
  }
  return f.h;
}

std::uint64_t observer_hash(const Checkpoint& c) {
  return observer_hash(c.front_track, c.energies, c.velocity_traces, c.kinetic_profiles);
}

void check_checkpoint_fits(const Checkpoint& c, const ColumnModel& m, double dt, Method method) {
  if (c.model_hash != model_hash(m, dt))
    throw std::runtime_error(
        "the column this grainpulse builds from the stored scene differs from the checkpoint's "
        "(another version or build of grainpulse?): it cannot continue bit-identically");
  const std::size_t N = m.grain_count();
  const auto& s = c.state;
  // z always, x from 2D, y from 3D; the jerks b only for Gear.
  const bool has_x = m.dimension >= 2, has_y = m.dimension >= 3, gear = method == Method::Gear3;
  auto sized = [&](const GrainArray& v, bool wanted) { return v.size() == (wanted ? N : 0); };
  if (!sized(s.uz, true) || !sized(s.vz, true) || !sized(s.az, true) || !sized(s.ux, has_x) || !sized(s.vx, has_x) ||
      !sized(s.ax, has_x) || !sized(s.bz, gear) || !sized(s.bx, gear && has_x) || !sized(s.uy, has_y) ||
      !sized(s.vy, has_y) || !sized(s.ay, has_y) || !sized(s.by, gear && has_y))
    throw std::runtime_error(fmt::format("checkpoint arrays do not match the column ({} grains)", N));
  if (s.active_from < 1 || s.active_from >= m.rows || c.front_row < 0 || c.front_row >= m.rows)
    throw std::runtime_error("checkpoint rows lie outside the column");
  if (state_hash(s) != c.state_hash)
    throw std::runtime_error("checkpoint state does not match its stored hash (torn or corrupt write)");
  if (observer_hash(c) != c.observer_hash)
    throw std::runtime_error("checkpoint front track / energies / recorder samples do not match their stored hash (torn or corrupt write)");
}

}  // namespace gp
