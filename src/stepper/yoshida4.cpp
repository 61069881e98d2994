#include "stepper/yoshida4.hpp"

#include <cmath>
#include <tuple>
#include <utility>

#include "stepper/stepper.hpp"

namespace gp {

void kick_drift_kick(Stepper& st, ColumnState& s, int lo, double h) {
  const ColumnModel& m = st.model();
  const std::size_t b = first_grain_of_row(m, lo), N = m.grain_count();
  const double half = 0.5 * h;
  double* __restrict uz = s.uz.data();
  double* __restrict vz = s.vz.data();
  const double* __restrict az = s.az.data();
  for (std::size_t i = b; i < N; ++i) {
    vz[i] += half * az[i];
    uz[i] += h * vz[i];
  }
  // The sideways components the state carries: x from 2D, y from 3D.
  for (auto [u, v, a] : {std::tuple{&s.ux, &s.vx, &s.ax}, std::tuple{&s.uy, &s.vy, &s.ay}})
    if (!u->empty())
      for (std::size_t i = b; i < N; ++i) {
        (*v)[i] += half * (*a)[i];
        (*u)[i] += h * (*v)[i];
      }
  st.compute_accelerations(s, lo);
  for (std::size_t i = b; i < N; ++i) vz[i] += half * az[i];
  for (auto [v, a] : {std::pair{&s.vx, &s.ax}, std::pair{&s.vy, &s.ay}})
    if (!v->empty())
      for (std::size_t i = b; i < N; ++i) (*v)[i] += half * (*a)[i];
}

int yoshida4_step(Stepper& st, ColumnState& s, int lo, double dt) {
  static const double w1 = 1.0 / (2.0 - std::cbrt(2.0));
  static const double w0 = 1.0 - 2.0 * w1;
  kick_drift_kick(st, s, lo, w1 * dt);
  kick_drift_kick(st, s, lo, w0 * dt);
  kick_drift_kick(st, s, lo, w1 * dt);
  return 3;
}

}  // namespace gp
