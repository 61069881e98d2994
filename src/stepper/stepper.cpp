#include "stepper/stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stepper/chain_kernel.hpp"
#include "stepper/contact_list_kernel.hpp"
#include "stepper/dopri5.hpp"
#include "kinds/column_kind.hpp"
#include "stepper/gear_start.hpp"
#include "stepper/thread_team.hpp"
#include "stepper/yoshida4.hpp"

namespace gp {

namespace {

bool row_at_rest(const ColumnModel& m, const ColumnState& s, int row) {
  const std::size_t b = std::size_t(row) * m.layer_size(), e = b + m.layer_size();
  for (std::size_t i = b; i < e; ++i) {
    if (s.uz[i] != 0.0 || s.vz[i] != 0.0 || s.az[i] != 0.0) return false;
    if (!s.ux.empty() && (s.ux[i] != 0.0 || s.vx[i] != 0.0 || s.ax[i] != 0.0)) return false;
    if (!s.uy.empty() && (s.uy[i] != 0.0 || s.vy[i] != 0.0 || s.ay[i] != 0.0)) return false;
    if (!s.bz.empty() && (s.bz[i] != 0.0 || (!s.bx.empty() && s.bx[i] != 0.0) || (!s.by.empty() && s.by[i] != 0.0)))
      return false;
  }
  return true;
}

kernel::ChainView chain_view(const ColumnModel& m, ColumnState& s) {
  kernel::ChainView c;
  c.n = m.rows;
  c.delta0 = m.delta0.data();
  c.f0 = m.f0.data();
  c.inv_mass = m.inv_mass.data();
  c.residual = m.residual_fz.empty() ? nullptr : m.residual_fz.data();
  c.u = s.uz.data();
  c.v = s.vz.data();
  c.a = s.az.data();
  return c;
}

kernel::LatticeView lattice_view(const ColumnModel& m, const kernel::LatticeBonds& bonds, ColumnState& s) {
  kernel::LatticeView L;
  L.width = m.width;
  L.rows = m.rows;
  L.bonds = &bonds;
  L.inv_mass = m.inv_mass.data();
  L.residual_x = m.residual_fx.empty() ? nullptr : m.residual_fx.data();
  L.residual_z = m.residual_fz.empty() ? nullptr : m.residual_fz.data();
  L.ux = s.ux.data();
  L.uz = s.uz.data();
  L.vx = s.vx.data();
  L.vz = s.vz.data();
  L.ax = s.ax.data();
  L.az = s.az.data();
  return L;
}

kernel::LayerView layer_view(const ColumnModel& m, const kernel::LayerBonds& bonds, ColumnState& s) {
  kernel::LayerView V;
  V.breadth = m.breadth;
  V.layers = m.rows;
  V.bonds = &bonds;
  V.inv_mass = m.inv_mass.data();
  V.residual_x = m.residual_fx.empty() ? nullptr : m.residual_fx.data();
  V.residual_y = m.residual_fy.empty() ? nullptr : m.residual_fy.data();
  V.residual_z = m.residual_fz.empty() ? nullptr : m.residual_fz.data();
  V.ux = s.ux.data(), V.uy = s.uy.data(), V.uz = s.uz.data();
  V.vx = s.vx.data(), V.vy = s.vy.data(), V.vz = s.vz.data();
  V.ax = s.ax.data(), V.ay = s.ay.data(), V.az = s.az.data();
  return V;
}

}  // namespace

std::int64_t steps_until_time(const ColumnState& s, double dt, double t) {
  const double n = std::ceil(t / dt);
  if (!(n < 4e18)) return std::numeric_limits<std::int64_t>::max();  // never (run.max_time unbounded)
  std::int64_t k = std::max<std::int64_t>(1, std::int64_t(n) - s.step);
  // t/dt is rounded: settle on the first k at which step()'s own time, (step + k)·dt, reaches t.
  while (k > 1 && double(s.step + k - 1) * dt >= t) --k;
  while (double(s.step + k) * dt < t) ++k;
  return k;
}

int first_row_in_motion(const ColumnModel& m, const ColumnState& s, int from_row) {
  int r = std::max(from_row, 0);
  while (r < m.rows && row_at_rest(m, s, r)) ++r;
  return r;
}

Stepper::Stepper(const ColumnModel& m, StepConfig cfg) : m_(m), cfg_(cfg) {
  cfg_.threads = std::clamp(cfg_.threads, 1, 256);
  cfg_.min_grains_per_thread = std::max(1, cfg_.min_grains_per_thread);
  cfg_.chain_pass_steps = std::clamp(cfg_.chain_pass_steps, 1, 1024);
  switch (column_kind(m_.dimension).kernel) {
    case StepKernel::Chain: break;
    case StepKernel::Rows:
      bonds_ = kernel::build_lattice_bonds(m_);
      scratch_.assign(cfg_.threads, kernel::LatticeScratch(m_.width));
      break;
    case StepKernel::Layers:
      layer_bonds_ = kernel::build_layer_bonds(m_);
      layer_scratch_.assign(cfg_.threads, kernel::LayerScratch(m_.breadth));
      break;
  }
  if (cfg_.method == Method::DormandPrince)
    dopri_ = std::make_unique<Dopri5Integrator>(m_, cfg_.tolerance, cfg_.velocity_scale, cfg_.omega_ref, cfg_.active_region,
                                                cfg_.active_margin);
}
Stepper::~Stepper() = default;

std::string Stepper::kernel_name() const {
  if (m_.dimension == 1) return "chain";
  if (use_layers()) return "close-packed layers";
  if (m_.dimension == 3)
    return "contact list (3D): " + (cfg_.force_contact_list ? std::string("requested") : layer_bonds_.why_not);
  if (use_lattice()) return "lattice rows";
  return "contact list: " + (cfg_.force_contact_list ? std::string("requested") : bonds_.why_not);
}

// Threads worth starting for a step over rows [lo, rows).
int Stepper::team_size(int lo) const {
  if (cfg_.threads <= 1) return 1;
  if (uses_contact_list()) return 1;  // the contact-list kernel is serial
  const long grains = long(m_.rows - lo) * m_.layer_size();
  return int(std::clamp<long>(grains / cfg_.min_grains_per_thread, 1, cfg_.threads));
}

// The rows whose accelerations a step computes are [max(lo−1, 1), rows): the row
// just below the active region too, as the contact-list kernel does (it is at
// rest there, so its acceleration is exactly zero either way).
void Stepper::accelerations_part(ColumnState& s, int lo, int t, int T, bool kick) {
  const double h = 0.5 * cfg_.dt;
  if (m_.dimension == 1) {
    auto [b, e] = kernel::team_part(std::max(lo, 1), m_.rows, t, T);
    kernel::chain_accelerations(chain_view(m_, s), m_.law, int(b), int(e), kick, h);
  } else if (use_layers()) {
    auto [b, e] = kernel::team_part(std::max(lo - 1, 1), m_.rows, t, T);
    kernel::layer_accelerations(layer_view(m_, layer_bonds_, s), m_.law, layer_scratch_[t], int(b), int(e), kick, lo, h);
  } else {
    auto [b, e] = kernel::team_part(std::max(lo - 1, 1), m_.rows, t, T);
    if (b < e)
      kernel::lattice_accelerations(lattice_view(m_, bonds_, s), m_.law, scratch_[t], int(b), int(e), kick, lo, h);
  }
}

void Stepper::compute_accelerations(ColumnState& s, int from_row) {
  const int lo = std::max(from_row, 1);
  if (uses_contact_list()) {
    kernel::contact_list_accelerations(m_, s, lo - 1);
    return;
  }
  const int T = team_size(lo);
  kernel::run_team(T, [&](int t, int nt) { accelerations_part(s, lo, t, nt, false); });
}

void Stepper::prepare(ColumnState& s) {
  const std::size_t N = m_.grain_count();
  if (cfg_.method == Method::Gear3) {
    s.bz.assign(N, 0.0);
    if (!s.ux.empty()) s.bx.assign(N, 0.0);
    if (!s.uy.empty()) s.by.assign(N, 0.0);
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
  last_integrated_ = long(m_.rows - lo) * m_.layer_size();
  s.time = double(s.step + 1) * cfg_.dt;
  s.step += 1;
}

long long Stepper::step_many(ColumnState& s, std::int64_t k, StepRecording* rec) {
  // A recording starts as the window's velocities now: grains below the active region, which the
  // passes do not touch, keep them; every grain a pass or step integrates records its own.
  std::size_t slot = 0;
  if (rec) {
    const std::size_t width = std::size_t(rec->hi - rec->lo);
    rec->steps.clear();
    for (std::int64_t t = s.step + 1; t <= s.step + k; ++t)
      if (t % rec->every == 0) rec->steps.push_back(t);
    rec->active_from.assign(rec->steps.size(), s.active_from);
    rec->vz.resize(rec->steps.size() * width);
    for (std::size_t j = 0; j < rec->steps.size(); ++j)
      std::copy(s.vz.begin() + rec->lo, s.vz.begin() + rec->hi, rec->vz.begin() + j * width);
  }
  long long grain_steps = 0;
  while (k > 0) {
    const int steps = chain_pass_length(s, k);
    if (steps < 2) {
      step(s);
      last_pass_ = 1;
      grain_steps += last_integrated_;
      --k;
      if (rec && slot < rec->steps.size() && rec->steps[slot] == s.step) {
        rec->active_from[slot] = s.active_from;
        std::copy(s.vz.begin() + rec->lo, s.vz.begin() + rec->hi, rec->vz.begin() + slot++ * (rec->hi - rec->lo));
      }
      continue;
    }
    const int lo = cfg_.active_region ? s.active_from : 1;
    kernel::ChainPassRecord pass_record;
    if (rec) {
      record_at_.assign(steps, nullptr);
      for (; slot < rec->steps.size() && rec->steps[slot] <= s.step + steps; ++slot) {
        rec->active_from[slot] = s.active_from;  // a pass grows the region only before it starts
        record_at_[rec->steps[slot] - s.step - 1] = rec->vz.data() + slot * (rec->hi - rec->lo);
      }
      pass_record = {rec->lo, rec->hi, record_at_.data()};
    }
    chain_verlet_pass(s, lo, steps, rec ? &pass_record : nullptr);
    force_evals_ += steps;
    last_pass_ = steps;
    last_integrated_ = m_.rows - lo;
    grain_steps += (long long)steps * last_integrated_;
    s.step += steps;
    s.time = double(s.step) * cfg_.dt;
    k -= steps;
  }
  return grain_steps;
}

// Steps the next pass of step_many() takes at once (after growing the active region as
// step() would): 1 unless 1D Verlet.
int Stepper::chain_pass_length(ColumnState& s, std::int64_t k) {
  if (m_.dimension != 1 || cfg_.method != Method::Verlet || cfg_.chain_pass_steps < 2 || k < 2) return 1;
  grow_active_region(s);
  const int lo = cfg_.active_region ? s.active_from : 1;
  // Passes of equal length: 20 steps at up to 16 a pass run as 10 + 10, not 16 + 4
  // (each pass streams the chain through memory once, however few its steps).
  const std::int64_t passes = (k + cfg_.chain_pass_steps - 1) / cfg_.chain_pass_steps;
  int steps = int((k + passes - 1) / passes);
  if (cfg_.active_region && lo > 1) {
    // The region may grow only between passes. Rows [lo, d) are at rest and the disturbance
    // spreads one row a step, so for d − lo − 3 steps the four rows at the edge stay at rest
    // and step() would not grow it either.
    const int d = first_row_in_motion(m_, s, lo);
    steps = int(std::min<long>(steps, long(d) - lo - 3));
  }
  return kernel::chain_pass_steps_fit(lo, m_.rows, team_size(lo), steps);
}

// One pass of `steps` Verlet steps over grains [lo, n), each thread of the team sweeping
// its contiguous part, with its borders' ghosts computed first (stepper/chain_blocked.hpp).
void Stepper::chain_verlet_pass(ColumnState& s, int lo, int steps, const kernel::ChainPassRecord* record) {
  const int T = team_size(lo);
  last_team_ = T;
  const kernel::ChainView c = chain_view(m_, s);
  const double h = 0.5 * cfg_.dt, dt = cfg_.dt;
  if (T == 1) {
    kernel::chain_verlet_pass_sweep(c, m_.law, h, dt, lo, m_.rows, steps, nullptr, nullptr, record);
    return;
  }
  // Border t (t ≥ 1) sits at the first grain of part t: u of grains b − 1 and b for each step.
  ghosts_.resize(std::size_t(T) * 2 * steps);
  for (int t = 1; t < T; ++t)
    kernel::chain_border_ghosts(c, m_.law, h, dt, lo, steps, int(kernel::team_part(lo, m_.rows, t, T).first),
                                &ghosts_[std::size_t(t) * 2 * steps], ghost_copy_);
  kernel::run_team(T, [&](int t, int nt) {
    auto [b, e] = kernel::team_part(lo, m_.rows, t, nt);
    const double* below = t > 0 ? &ghosts_[std::size_t(t) * 2 * steps] : nullptr;
    const double* above = t + 1 < nt ? &ghosts_[std::size_t(t + 1) * 2 * steps + steps] : nullptr;
    kernel::chain_verlet_pass_sweep(c, m_.law, h, dt, int(b), int(e), steps, below, above, record);
  });
}

// Velocity Verlet: v += (dt/2) a; u += dt v; a = a(u); v += (dt/2) a.
// On one thread the kernels fuse the three passes row by row, and so does each
// thread of a team on its block of rows (no barrier inside the step).
void Stepper::verlet_step(ColumnState& s, int lo) {
  const double dt = cfg_.dt, h = 0.5 * cfg_.dt;
  const int T = team_size(lo);
  last_team_ = T;
  if (uses_contact_list()) {
    const std::size_t b = first_grain_of_row(m_, lo), N = m_.grain_count();
    kernel::lattice_drift(lattice_view(m_, bonds_, s), h, dt, b, N);
    if (!s.uy.empty())
      for (std::size_t i = b; i < N; ++i) {
        s.vy[i] += h * s.ay[i];
        s.uy[i] += dt * s.vy[i];
      }
    kernel::contact_list_accelerations(m_, s, lo - 1);
    for (std::size_t i = b; i < N; ++i) s.vz[i] += h * s.az[i];
    for (std::size_t i = b; i < N; ++i) s.vx[i] += h * s.ax[i];
    if (!s.uy.empty())
      for (std::size_t i = b; i < N; ++i) s.vy[i] += h * s.ay[i];
    return;
  }
  if (use_layers()) {
    layer_verlet_step(s, lo, T);
    return;
  }
  if (T == 1) {
    if (m_.dimension == 1)
      kernel::chain_verlet_fused(chain_view(m_, s), m_.law, h, dt, lo);
    else
      kernel::lattice_verlet_fused(lattice_view(m_, bonds_, s), m_.law, scratch_[0], std::max(lo - 1, 1), lo, h, dt);
    return;
  }
  if (m_.dimension == 2) {
    // Each thread takes a contiguous block of rows through the whole fused step; the
    // two rows bordering its block, which its neighbours drift meanwhile, it reads
    // from ghosts drifted here first. No barrier inside the step.
    const kernel::LatticeView L = lattice_view(m_, bonds_, s);
    const int W = m_.width, r0 = std::max(lo - 1, 1);
    ghosts_.resize(std::size_t(T) * 4 * W);
    for (int t = 0; t < T; ++t) {
      auto [b, e] = kernel::team_part(r0, m_.rows, t, T);
      if (t > 0) kernel::lattice_ghost_row(L, int(b) - 1, lo, h, dt, &ghosts_[std::size_t(t) * 4 * W]);
      if (e < m_.rows) kernel::lattice_ghost_row(L, int(e), lo, h, dt, &ghosts_[std::size_t(t) * 4 * W + 2 * W]);
    }
    kernel::run_team(T, [&](int t, int nt) {
      auto [b, e] = kernel::team_part(r0, m_.rows, t, nt);
      const double* g = &ghosts_[std::size_t(t) * 4 * W];
      kernel::lattice_verlet_fused_part(L, m_.law, scratch_[t], int(b), int(e), lo, h, dt,
                                        {t > 0 ? g : nullptr, e < m_.rows ? g + 2 * W : nullptr});
    });
    return;
  }
  // 1D: the same, each thread's part of [lo, n) in one fused pass, with the grains
  // just outside it drifted into ghosts first.
  const kernel::ChainView c = chain_view(m_, s);
  ghosts_.resize(std::size_t(T) * 2);
  for (int t = 0; t < T; ++t) {
    auto [b, e] = kernel::team_part(lo, m_.rows, t, T);
    if (t > 0) ghosts_[2 * t] = kernel::chain_drifted_u(c, h, dt, int(b) - 1);
    if (e < m_.rows) ghosts_[2 * t + 1] = kernel::chain_drifted_u(c, h, dt, int(e));
  }
  kernel::run_team(T, [&](int t, int nt) {
    auto [b, e] = kernel::team_part(lo, m_.rows, t, nt);
    kernel::chain_verlet_fused_part(c, m_.law, h, dt, int(b), int(e), t > 0 ? &ghosts_[2 * t] : nullptr,
                                    e < m_.rows ? &ghosts_[2 * t + 1] : nullptr);
  });
}

// The 3D Verlet step: as the 2D one, by layers. Each thread takes a contiguous block
// of layers through the whole fused step, reading the two layers bordering it (which
// its neighbours drift meanwhile) from ghosts drifted here first.
void Stepper::layer_verlet_step(ColumnState& s, int lo, int T) {
  const double dt = cfg_.dt, h = 0.5 * cfg_.dt;
  const kernel::LayerView V = layer_view(m_, layer_bonds_, s);
  const int l0 = std::max(lo - 1, 1);
  const std::size_t PL = std::size_t(m_.layer_size());
  if (T == 1) {
    kernel::layer_verlet_fused_part(V, m_.law, layer_scratch_[0], l0, m_.rows, lo, h, dt, {});
    return;
  }
  ghosts_.resize(std::size_t(T) * 6 * PL);
  for (int t = 0; t < T; ++t) {
    auto [b, e] = kernel::team_part(l0, m_.rows, t, T);
    if (t > 0) kernel::layer_ghost(V, int(b) - 1, lo, h, dt, &ghosts_[std::size_t(t) * 6 * PL]);
    if (e < m_.rows) kernel::layer_ghost(V, int(e), lo, h, dt, &ghosts_[std::size_t(t) * 6 * PL + 3 * PL]);
  }
  kernel::run_team(T, [&](int t, int nt) {
    auto [b, e] = kernel::team_part(l0, m_.rows, t, nt);
    const double* g = &ghosts_[std::size_t(t) * 6 * PL];
    kernel::layer_verlet_fused_part(V, m_.law, layer_scratch_[t], int(b), int(e), lo, h, dt,
                                    {t > 0 ? g : nullptr, e < m_.rows ? g + 3 * PL : nullptr});
  });
}

// Gear's 4-value predictor–corrector for second-order equations (Allen &
// Tildesley): Taylor predictor, one force evaluation, corrector coefficients
// (1/6, 5/6, 1, 1/3) applied to Δ = (dt²/2)(a_evaluated − a_predicted).
void Stepper::gear3_step(ColumnState& s, int lo) {
  const double dt = cfg_.dt, dt2 = dt * dt / 2.0, dt3 = dt * dt * dt / 6.0;
  const std::size_t N = m_.grain_count();
  auto predict = [&](GrainArray& u, GrainArray& v, GrainArray& a, GrainArray& j, std::vector<double>& a_pred, std::size_t b,
                     std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      u[i] += dt * v[i] + dt2 * a[i] + dt3 * j[i];
      v[i] += dt * a[i] + dt2 * j[i];
      a_pred[i] = a[i] + dt * j[i];
    }
  };
  auto correct = [&](GrainArray& u, GrainArray& v, GrainArray& a, GrainArray& j, const std::vector<double>& a_pred,
                     std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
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
  a_pred_z_.resize(N);
  const bool two_d = !s.ux.empty(), three_d = !s.uy.empty();
  if (two_d) a_pred_x_.resize(N);
  if (three_d) a_pred_y_.resize(N);
  const long g_lo = long(first_grain_of_row(m_, lo)), g_end = long(N);
  auto predict_part = [&](int t, int nt) {
    auto [b, e] = kernel::team_part(g_lo, g_end, t, nt);
    predict(s.uz, s.vz, s.az, s.bz, a_pred_z_, b, e);
    if (two_d) predict(s.ux, s.vx, s.ax, s.bx, a_pred_x_, b, e);
    if (three_d) predict(s.uy, s.vy, s.ay, s.by, a_pred_y_, b, e);
  };
  auto correct_part = [&](int t, int nt) {
    auto [b, e] = kernel::team_part(g_lo, g_end, t, nt);
    correct(s.uz, s.vz, s.az, s.bz, a_pred_z_, b, e);
    if (two_d) correct(s.ux, s.vx, s.ax, s.bx, a_pred_x_, b, e);
    if (three_d) correct(s.uy, s.vy, s.ay, s.by, a_pred_y_, b, e);
  };
  if (uses_contact_list()) {
    last_team_ = 1;
    predict_part(0, 1);
    kernel::contact_list_accelerations(m_, s, lo - 1);
    correct_part(0, 1);
    return;
  }
  const int T = team_size(lo);
  last_team_ = T;
  kernel::run_team(T, [&](int t, int nt) {
    predict_part(t, nt);
    kernel::team_barrier();
    accelerations_part(s, lo, t, nt, false);
    kernel::team_barrier();
    correct_part(t, nt);
  });
}

}  // namespace gp
