#include "stepper/gear_start.hpp"

#include "stepper/stepper.hpp"

namespace gp {

void initialise_gear_jerk(Stepper& st, ColumnState& s) {
  const ColumnModel& m = st.model();
  const std::size_t N = m.grain_count();
  const double h = 1e-4 * st.config().dt;
  // The components the state carries: z, then x from 2D, then y from 3D.
  auto accelerations_at = [&](double sign) {
    ColumnState t = s;
    for (std::size_t i = 0; i < N; ++i) t.uz[i] += sign * h * s.vz[i];
    if (!s.ux.empty())
      for (std::size_t i = 0; i < N; ++i) t.ux[i] += sign * h * s.vx[i];
    if (!s.uy.empty())
      for (std::size_t i = 0; i < N; ++i) t.uy[i] += sign * h * s.vy[i];
    st.compute_accelerations(t, 1);
    return t;
  };
  const ColumnState plus = accelerations_at(+1.0), minus = accelerations_at(-1.0);
  auto jerk = [&](GrainArray& b, const GrainArray& ap, const GrainArray& am) {
    b.assign(N, 0.0);
    for (std::size_t i = 0; i < N; ++i)
      if (m.inv_mass[i] > 0) b[i] = (ap[i] - am[i]) / (2.0 * h);
  };
  jerk(s.bz, plus.az, minus.az);
  if (!s.ux.empty()) jerk(s.bx, plus.ax, minus.ax);
  if (!s.uy.empty()) jerk(s.by, plus.ay, minus.ay);
}

}  // namespace gp
