#include "stepper/stepper.hpp"

#include <algorithm>
#include <cmath>

#include "stepper/dopri5.hpp"
#include "stepper/gear_start.hpp"
#include "stepper/yoshida4.hpp"

namespace gp {

namespace {

// 1D chain: contact c joins grains c and c+1.
template <class Law>
void accel_chain(const ColumnModel& m, ColumnState& s, int lo, const Law& law, double* __restrict df) {
  const int N = m.rows;
  const double* __restrict u = s.uz.data();
  const double* __restrict d0 = m.delta0.data();
  const double* __restrict f0 = m.f0.data();
  const double* __restrict im = m.inv_mass.data();
  double* __restrict a = s.az.data();
  const int c0 = std::max(lo - 1, 0);
  for (int c = c0; c < N - 1; ++c) {
    double d = d0[c] - (u[c + 1] - u[c]);
    df[c] = law.contact_force(d) - f0[c];
  }
  const int i0 = std::max(lo, 1);
  for (int i = i0; i < N - 1; ++i) a[i] = (df[i - 1] - df[i]) * im[i];
  a[N - 1] = df[N - 2] * im[N - 1];
  if (!m.residual_fz.empty())
    for (int i = i0; i < N; ++i) a[i] += m.residual_fz[i] * im[i];
}

// 2D lattice: general contact list (periodic images are pre-resolved in d0).
template <class Law>
void accel_lattice(const ColumnModel& m, ColumnState& s, int lo, const Law& law) {
  const int W = m.width;
  const int row0 = std::max(lo - 1, 0);
  const std::size_t g0 = std::size_t(row0) * W, N = m.grain_count();
  std::fill(s.ax.begin() + g0, s.ax.end(), 0.0);
  std::fill(s.az.begin() + g0, s.az.end(), 0.0);
  const double* __restrict ux = s.ux.data();
  const double* __restrict uz = s.uz.data();
  double* __restrict ax = s.ax.data();
  double* __restrict az = s.az.data();
  const double* __restrict im = m.inv_mass.data();
  const std::size_t nc = m.contact_count();
  for (std::size_t c = m.contact_row_begin[row0]; c < nc; ++c) {
    const int a = m.ca[c], b = m.cb[c];
    const double dx = ux[b] - ux[a], dz = uz[b] - uz[a];
    const double bx = m.d0x[c] + dx, bz = m.d0z[c] + dz;
    const double sq = 2.0 * (m.d0x[c] * dx + m.d0z[c] * dz) + dx * dx + dz * dz;
    const double r0 = m.r0[c];
    const double r = std::sqrt(r0 * r0 + sq);
    const double d = m.delta0[c] - sq / (r + r0);
    const double f = law.contact_force(d);
    const double fx = f * bx / r - m.f0x[c];
    const double fz = f * bz / r - m.f0z[c];
    ax[b] += fx * im[b];
    az[b] += fz * im[b];
    ax[a] -= fx * im[a];
    az[a] -= fz * im[a];
  }
  if (!m.residual_fz.empty())
    for (std::size_t i = g0; i < N; ++i) {
      ax[i] += m.residual_fx[i] * im[i];
      az[i] += m.residual_fz[i] * im[i];
    }
}

bool row_at_rest(const ColumnModel& m, const ColumnState& s, int row) {
  const std::size_t b = std::size_t(row) * m.width, e = b + m.width;
  for (std::size_t i = b; i < e; ++i) {
    if (s.uz[i] != 0.0 || s.vz[i] != 0.0 || s.az[i] != 0.0) return false;
    if (m.dimension == 2 && (s.ux[i] != 0.0 || s.vx[i] != 0.0 || s.ax[i] != 0.0)) return false;
    if (!s.bz.empty() && (s.bz[i] != 0.0 || (m.dimension == 2 && s.bx[i] != 0.0))) return false;
  }
  return true;
}

}  // namespace

Stepper::Stepper(const ColumnModel& m, StepConfig cfg) : m_(m), cfg_(cfg), df_(m.contact_count() + 1, 0.0) {
  if (cfg_.method == Method::DormandPrince)
    dopri_ = std::make_unique<Dopri5Integrator>(m_, cfg_.tolerance, cfg_.velocity_scale, cfg_.omega_ref, cfg_.active_region,
                                                cfg_.active_margin);
}
Stepper::~Stepper() = default;

void Stepper::compute_accelerations(ColumnState& s, int from_row) {
  const int lo = std::max(from_row, 1);
  dispatch_force_law(m_.law, [&](const auto& law) {
    if (m_.dimension == 1)
      accel_chain(m_, s, lo, law, df_.data());
    else
      accel_lattice(m_, s, lo, law);
    return 0;
  });
}

void Stepper::prepare(ColumnState& s) {
  const std::size_t N = m_.grain_count();
  if (cfg_.method == Method::Gear3) {
    s.bz.assign(N, 0.0);
    if (m_.dimension == 2) s.bx.assign(N, 0.0);
  }
  if (!cfg_.active_region) s.active_from = 1;
  compute_accelerations(s, 1);
  if (cfg_.method == Method::Gear3 && !cfg_.gear_zero_start) initialise_gear_jerk(*this, s);  // stepper/gear_start.hpp
  if (cfg_.active_region) {
    // Start just below the highest row that is not at rest.
    int top_moving = 0;
    for (int r = m_.rows - 1; r >= 1; --r)
      if (!row_at_rest(m_, s, r)) top_moving = r;
    s.active_from = top_moving == 0 ? m_.rows - 1 : top_moving;
    grow_active_region(s);
  }
}

// The disturbance spreads at most one row per step; keeping the four rows at the
// edge exactly at rest guarantees that the rows below feel exactly zero force,
// as they would if they were integrated.
void Stepper::grow_active_region(ColumnState& s) {
  if (!cfg_.active_region) return;
  while (s.active_from > 1) {
    bool quiet = true;
    for (int r = s.active_from; r < std::min(s.active_from + 4, m_.rows) && quiet; ++r) quiet = row_at_rest(m_, s, r);
    if (quiet) break;
    s.active_from = std::max(1, s.active_from - cfg_.active_margin);
  }
}

void Stepper::step(ColumnState& s) {
  grow_active_region(s);
  int lo = cfg_.active_region ? s.active_from : 1;
  if (cfg_.method == Method::Gear3)
    gear3_step(s, lo);
  else if (cfg_.method == Method::Yoshida4)
    force_evals_ += yoshida4_step(*this, s, lo, cfg_.dt) - 1;  // stepper/yoshida4.cpp
  else if (cfg_.method == Method::DormandPrince)
    force_evals_ += dopri_->advance(*this, s, lo, cfg_.dt) - 1;  // stepper/dopri5.cpp; may lower lo
  else
    verlet_step(s, lo);
  force_evals_ += 1;
  last_integrated_ = long(m_.rows - lo) * m_.width;
  s.time = double(s.step + 1) * cfg_.dt;
  s.step += 1;
}

void Stepper::verlet_step(ColumnState& s, int lo) {
  const double dt = cfg_.dt, h = 0.5 * cfg_.dt;
  const std::size_t b = first_grain_of_row(m_, lo), N = m_.grain_count();
  double* __restrict uz = s.uz.data();
  double* __restrict vz = s.vz.data();
  const double* __restrict az = s.az.data();
  for (std::size_t i = b; i < N; ++i) {
    vz[i] += h * az[i];
    uz[i] += dt * vz[i];
  }
  if (m_.dimension == 2)
    for (std::size_t i = b; i < N; ++i) {
      s.vx[i] += h * s.ax[i];
      s.ux[i] += dt * s.vx[i];
    }
  compute_accelerations(s, lo);
  for (std::size_t i = b; i < N; ++i) vz[i] += h * az[i];
  if (m_.dimension == 2)
    for (std::size_t i = b; i < N; ++i) s.vx[i] += h * s.ax[i];
}

// Gear's 4-value predictor–corrector for second-order equations (Allen &
// Tildesley): Taylor predictor, one force evaluation, corrector coefficients
// (1/6, 5/6, 1, 1/3) applied to Δ = (dt²/2)(a_evaluated − a_predicted).
void Stepper::gear3_step(ColumnState& s, int lo) {
  const double dt = cfg_.dt, dt2 = dt * dt / 2.0, dt3 = dt * dt * dt / 6.0;
  const std::size_t b = first_grain_of_row(m_, lo), N = m_.grain_count();
  auto predict = [&](std::vector<double>& u, std::vector<double>& v, std::vector<double>& a, std::vector<double>& j,
                     std::vector<double>& a_pred) {
    for (std::size_t i = b; i < N; ++i) {
      u[i] += dt * v[i] + dt2 * a[i] + dt3 * j[i];
      v[i] += dt * a[i] + dt2 * j[i];
      a_pred[i] = a[i] + dt * j[i];
    }
  };
  auto correct = [&](std::vector<double>& u, std::vector<double>& v, std::vector<double>& a, std::vector<double>& j,
                     const std::vector<double>& a_pred) {
    for (std::size_t i = b; i < N; ++i) {
      if (m_.inv_mass[i] == 0.0) {
        a[i] = 0.0;
        continue;
      }
      const double da = a[i] - a_pred[i];  // a holds the freshly evaluated acceleration
      u[i] += (1.0 / 6.0) * dt2 * da;
      v[i] += (5.0 / 6.0) * (dt / 2.0) * da;
      j[i] += (1.0 / 3.0) * (3.0 / dt) * da;
    }
  };
  std::vector<double>& apz = a_pred_z_;
  std::vector<double>& apx = a_pred_x_;
  apz.resize(N);
  predict(s.uz, s.vz, s.az, s.bz, apz);
  if (m_.dimension == 2) {
    apx.resize(N);
    predict(s.ux, s.vx, s.ax, s.bx, apx);
  }
  compute_accelerations(s, lo);
  correct(s.uz, s.vz, s.az, s.bz, apz);
  if (m_.dimension == 2) correct(s.ux, s.vx, s.ax, s.bx, apx);
}

}  // namespace gp
