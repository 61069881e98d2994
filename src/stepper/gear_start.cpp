#include "stepper/gear_start.hpp"

#include "stepper/stepper.hpp"

namespace gp {

void initialise_gear_jerk(Stepper& st, ColumnState& s) {
  const ColumnModel& m = st.model();
  const std::size_t N = m.grain_count();
  const bool two_d = m.dimension == 2;
  const double h = 1e-4 * st.config().dt;
  auto accelerations_at = [&](double sign) {
    ColumnState t = s;
    for (std::size_t i = 0; i < N; ++i) t.uz[i] += sign * h * s.vz[i];
    if (two_d)
      for (std::size_t i = 0; i < N; ++i) t.ux[i] += sign * h * s.vx[i];
    st.compute_accelerations(t, 1);
    return t;
  };
  const ColumnState plus = accelerations_at(+1.0), minus = accelerations_at(-1.0);
  s.bz.assign(N, 0.0);
  for (std::size_t i = 0; i < N; ++i)
    if (m.inv_mass[i] > 0) s.bz[i] = (plus.az[i] - minus.az[i]) / (2.0 * h);
  if (two_d) {
    s.bx.assign(N, 0.0);
    for (std::size_t i = 0; i < N; ++i)
      if (m.inv_mass[i] > 0) s.bx[i] = (plus.ax[i] - minus.ax[i]) / (2.0 * h);
  }
}

}  // namespace gp
