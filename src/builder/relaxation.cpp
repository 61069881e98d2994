#include "builder/relaxation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <fmt/format.h>

#include "builder/ground_state.hpp"
#include "stepper/stepper.hpp"

namespace gp {

namespace {

constexpr int kCheckEvery = 50;  // steps between force / KE / collapse checks

double kinetic_energy(const ColumnModel& m, const ColumnState& s) {
  double ke = 0.0;
  for (std::size_t i = 0; i < m.grain_count(); ++i) {
    if (!m.present[i]) continue;
    ke += 0.5 * m.mass[i] * speed2(s, i);
  }
  return ke;
}

double max_contact_force(const ColumnModel& m) {
  double f = 0.0;
  for (double x : m.f0) f = std::max(f, std::fabs(x));
  return f;
}

// Largest net force on a free grain in the current state (the accelerations
// include gravity and every contact through residual_f), relative to fmax.
double net_force(const ColumnModel& m, const ColumnState& s, double fmax) {
  double worst = 0.0;
  for (std::size_t i = 0; i < m.grain_count(); ++i) {
    if (m.inv_mass[i] == 0.0) continue;
    double a2 = s.az[i] * s.az[i];
    if (!s.ax.empty()) a2 += s.ax[i] * s.ax[i];
    if (!s.ay.empty()) a2 += s.ay[i] * s.ay[i];
    worst = std::max(worst, m.mass[i] * std::sqrt(a2));
  }
  return fmax > 0 ? worst / fmax : worst;
}

double max_bond_change(const ColumnModel& m, const ColumnState& s) {
  double worst = 0.0;
  for (std::size_t c = 0; c < m.contact_count(); ++c)
    worst = std::max(worst, std::fabs(contact_overlap(m, s, c) - m.delta0[c]));
  return worst;
}

// Smallest centre distance − r_c over the watched pairs (periodic in x, and in y in 3D).
double min_gap(const ColumnModel& m, const ColumnState& s, const GrainPairs& pairs) {
  double gap = 1e300;
  for (auto [a, b] : pairs) {
    double dx = grain_x(m, s, b) - grain_x(m, s, a);
    dx -= m.box_width * std::round(dx / m.box_width);
    const double dz = grain_z(m, s, b) - grain_z(m, s, a);
    if (s.uy.empty()) {
      gap = std::min(gap, std::hypot(dx, dz) - m.r_c);
      continue;
    }
    double dy = grain_y(m, s, b) - grain_y(m, s, a);
    dy -= m.box_breadth * std::round(dy / m.box_breadth);
    gap = std::min(gap, std::sqrt(dx * dx + dy * dy + dz * dz) - m.r_c);
  }
  return gap;
}

// One damped velocity-Verlet step; the damping is implicit in the closing half kick
// (v = (v½ + h a)/(1 + h b)), which keeps it stable for any b.
void damped_step(const ColumnModel& m, ColumnState& s, Stepper& st, double dt, double b) {
  const double h = 0.5 * dt, keep = 1.0 - h * b, shrink = 1.0 / (1.0 + h * b);
  const std::size_t N = m.grain_count();
  const bool two_d = !s.ux.empty(), three_d = !s.uy.empty();
  for (std::size_t i = 0; i < N; ++i) {
    s.vz[i] = keep * s.vz[i] + h * s.az[i];
    s.uz[i] += dt * s.vz[i];
    if (two_d) {
      s.vx[i] = keep * s.vx[i] + h * s.ax[i];
      s.ux[i] += dt * s.vx[i];
    }
    if (three_d) {
      s.vy[i] = keep * s.vy[i] + h * s.ay[i];
      s.uy[i] += dt * s.vy[i];
    }
  }
  st.compute_accelerations(s, 1);
  for (std::size_t i = 0; i < N; ++i) {
    s.vz[i] = (s.vz[i] + h * s.az[i]) * shrink;
    if (two_d) s.vx[i] = (s.vx[i] + h * s.ax[i]) * shrink;
    if (three_d) s.vy[i] = (s.vy[i] + h * s.ay[i]) * shrink;
  }
  s.step += 1;
  s.time = double(s.step) * dt;
}

double static_stability_dt(const ColumnModel& m) {
  // Gershgorin bound on ω_max from the static stiffnesses (as run/time_step.cpp, without the impact).
  const ContactLaw& law = m.law;
  std::vector<double> load(m.grain_count(), 0.0);
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const double d = std::max(m.delta0[c], 0.0);
    const double kn = std::max(law.stiffness(d), std::fabs(law.force(d)) / (m.r_c - d));
    load[m.ca[c]] += kn;
    load[m.cb[c]] += kn;
  }
  double w2 = 0.0;
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.inv_mass[i] > 0) w2 = std::max(w2, 2.0 * load[i] * m.inv_mass[i]);
  return 2.0 / std::sqrt(w2);
}

// Newton step restricted to rigid translations of whole rows: solves the
// block-tridiagonal system K Δ = F for one (Δx, Δz) per free row, with K the
// rows' mutual stiffness (per bond k n̂n̂ᵀ − (f/r)(1 − n̂n̂ᵀ)) and F the rows'
// net forces, moves every grain of a row by its Δ, and stops all grains.
// These row modes are what damped dynamics cannot relax quickly in a tall
// column (the whole column compacting, or shearing sideways, ω ≈ π c / 2H);
// inside a row nothing changes, so the floppy in-row contacts never enter.
void row_rigid_correction(const ColumnModel& m, ColumnState& s, Stepper& st) {
  // Components per row: x, [y,] z — as many as the column has dimensions, z last.
  const int W = m.layer_size(), H = m.rows, dim = m.dimension;
  const int n = dim * (H - 1);  // rows 1..H−1; row 0 is fixed
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < m.grain_count(); ++i) {
    const int r = int(i) / W;
    if (m.inv_mass[i] == 0.0 || r == 0) continue;
    if (dim >= 2) F[dim * (r - 1)] += m.mass[i] * s.ax[i];
    if (dim == 3) F[dim * (r - 1) + 1] += m.mass[i] * s.ay[i];
    F[dim * (r - 1) + dim - 1] += m.mass[i] * s.az[i];
  }
  const ContactLaw& law = m.law;
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const int a = m.ca[c], b = m.cb[c], ra = a / W, rb = b / W;
    if (ra == rb) continue;
    const double d = contact_overlap(m, s, c);
    if (!(d > 0)) continue;
    const double k = law.stiffness(d), f = law.force(d);
    double B[3][3] = {{k, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    if (dim == 2) {
      const double bx = m.d0x[c] + s.ux[b] - s.ux[a], bz = m.d0z[c] + s.uz[b] - s.uz[a];
      const double r = std::hypot(bx, bz), nn[2] = {bx / r, bz / r};
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) B[p][q] = k * nn[p] * nn[q] - (f / r) * ((p == q ? 1.0 : 0.0) - nn[p] * nn[q]);
    } else if (dim == 3) {
      const double bx = m.d0x[c] + s.ux[b] - s.ux[a], by = m.d0y[c] + s.uy[b] - s.uy[a],
                   bz = m.d0z[c] + s.uz[b] - s.uz[a];
      const double r = std::sqrt(bx * bx + by * by + bz * bz), nn[3] = {bx / r, by / r, bz / r};
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) B[p][q] = k * nn[p] * nn[q] - (f / r) * ((p == q ? 1.0 : 0.0) - nn[p] * nn[q]);
    }
    const int ka = ra > 0 ? dim * (ra - 1) : -1, kb = dim * (rb - 1);
    for (int p = 0; p < dim; ++p)
      for (int q = 0; q < dim; ++q) {
        t.emplace_back(kb + p, kb + q, B[p][q]);
        if (ka >= 0) {
          t.emplace_back(ka + p, ka + q, B[p][q]);
          t.emplace_back(ka + p, kb + q, -B[p][q]);
          t.emplace_back(kb + p, ka + q, -B[p][q]);
        }
      }
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  if (solver.info() != Eigen::Success) return;
  const Eigen::VectorXd D = solver.solve(F);
  if (solver.info() != Eigen::Success || !D.allFinite()) return;
  for (std::size_t i = 0; i < m.grain_count(); ++i) {
    const int r = int(i) / W;
    if (m.inv_mass[i] == 0.0 || r == 0) continue;
    if (dim >= 2) s.ux[i] += D[dim * (r - 1)];
    if (dim == 3) s.uy[i] += D[dim * (r - 1) + 1];
    s.uz[i] += D[dim * (r - 1) + dim - 1];
  }
  std::fill(s.vz.begin(), s.vz.end(), 0.0);
  std::fill(s.vx.begin(), s.vx.end(), 0.0);
  std::fill(s.vy.begin(), s.vy.end(), 0.0);
  st.compute_accelerations(s, 1);
}

}  // namespace

void store_static_imbalance(ColumnModel& m) {
  const std::size_t N = m.grain_count();
  const bool three_d = !m.f0y.empty();
  m.residual_fx.assign(N, 0.0);
  m.residual_fz.assign(N, 0.0);
  if (three_d) m.residual_fy.assign(N, 0.0);
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    m.residual_fx[m.cb[c]] += m.f0x[c];
    m.residual_fz[m.cb[c]] += m.f0z[c];
    m.residual_fx[m.ca[c]] -= m.f0x[c];
    m.residual_fz[m.ca[c]] -= m.f0z[c];
    if (three_d) m.residual_fy[m.cb[c]] += m.f0y[c], m.residual_fy[m.ca[c]] -= m.f0y[c];
  }
  for (std::size_t i = 0; i < N; ++i) {
    if (m.inv_mass[i] == 0.0) {
      m.residual_fx[i] = m.residual_fz[i] = 0.0;
      if (three_d) m.residual_fy[i] = 0.0;
      continue;
    }
    m.residual_fz[i] -= m.mass[i] * m.g;
  }
  if (m.dimension == 1) m.residual_fx.assign(N, 0.0);
}

double relative_imbalance(const ColumnModel& m) {
  double worst = 0.0;
  for (std::size_t i = 0; i < m.residual_fz.size(); ++i) {
    const double fx = m.residual_fx.empty() ? 0.0 : m.residual_fx[i], fz = m.residual_fz[i];
    const double fy = m.residual_fy.empty() ? 0.0 : m.residual_fy[i];
    worst = std::max(worst, fy == 0.0 ? std::hypot(fx, fz) : std::sqrt(fx * fx + fy * fy + fz * fz));
  }
  const double fmax = max_contact_force(m);
  return fmax > 0 ? worst / fmax : worst;
}

void rebase_on_state(ColumnModel& m, const ColumnState& s) {
  const std::size_t N = m.grain_count();
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const int a = m.ca[c], b = m.cb[c];
    const double d = contact_overlap(m, s, c);  // before the bond vector changes
    m.d0z[c] += s.uz[b] - s.uz[a];
    if (!s.ux.empty()) m.d0x[c] += s.ux[b] - s.ux[a];
    if (!s.uy.empty()) m.d0y[c] += s.uy[b] - s.uy[a];
    m.delta0[c] = d;
    m.r0[c] = m.r_c - d;
  }
  for (std::size_t i = 0; i < N; ++i) {
    m.z0[i] += s.uz[i];
    if (!s.ux.empty()) m.x0[i] += s.ux[i];
    if (!s.uy.empty()) m.y0[i] += s.uy[i];
  }
  // Voids have no mass and no contacts, so the relaxation never moves them, while the rows
  // around them settle (by ~0.4 r_c near the top of a 1000-row column at ε = 12.5 %). Move each
  // void with its row's mean shift, so pictures and run.h5 show it where its hole is.
  if (!s.ux.empty())
    for (int r = 0; r < m.rows; ++r) {
      const std::size_t b = std::size_t(r) * m.layer_size(), e = b + m.layer_size();
      double ux = 0, uy = 0, uz = 0;
      int n = 0;
      for (std::size_t i = b; i < e; ++i)
        if (m.present[i]) ux += s.ux[i], uz += s.uz[i], uy += s.uy.empty() ? 0.0 : s.uy[i], ++n;
      if (n == 0 || n == m.layer_size()) continue;
      for (std::size_t i = b; i < e; ++i)
        if (!m.present[i]) {
          m.x0[i] += ux / n, m.z0[i] += uz / n;
          if (!s.uy.empty()) m.y0[i] += uy / n;
        }
    }
  fill_static_forces(m);
  store_static_imbalance(m);
}

RelaxationReport relax_column(ColumnModel& m, const GrainPairs& void_pairs, const RelaxationSchedule& sch) {
  RelaxationReport r;
  const double fmax = max_contact_force(m);
  r.force_before = relative_imbalance(m);
  r.dt = sch.dt > 0 ? sch.dt : 0.5 * static_stability_dt(m);
  r.b0 = sch.b0;
  r.ramp_time = sch.ramp_time;
  const std::int64_t ramp_steps = std::max<std::int64_t>(1, std::llround(r.ramp_time / r.dt));

  ColumnState s = make_rest_state(m);
  StepConfig cfg{Method::Verlet, r.dt, false, 32};
  Stepper st(m, cfg);
  st.compute_accelerations(s, 1);

  auto check_collapse = [&] {
    r.max_bond_change = std::max(r.max_bond_change, max_bond_change(m, s));
    if (!void_pairs.empty()) r.min_void_gap = std::min(r.min_void_gap, min_gap(m, s, void_pairs));
    r.void_closed = r.min_void_gap < 0.0;
    r.reorganised = r.max_bond_change > sch.reorganise_limit;
    return r.void_closed || r.reorganised;
  };

  // 1. Hold b0 until the net force is negligible (or max_time: the column does not settle).
  const std::int64_t hold_steps = std::llround(sch.max_time / r.dt);
  const std::int64_t correct_every = std::max<std::int64_t>(1, std::llround(sch.row_correction_every / r.dt));
  for (std::int64_t k = 0; k < hold_steps; ++k) {
    damped_step(m, s, st, r.dt, r.b0);
    if (sch.row_correction_every > 0 && (k + 1) % correct_every == 0) {
      row_rigid_correction(m, s, st);
      r.row_corrections++;
    }
    if (k % kCheckEvery == 0) {
      r.ke_peak = std::max(r.ke_peak, kinetic_energy(m, s));
      if (check_collapse()) break;
      if (net_force(m, s, fmax) < sch.force_tol) {
        r.converged = true;
        break;
      }
    }
  }
  r.hold_time = s.time;
  if (r.void_closed || r.reorganised || !r.converged) {
    r.steps = s.step;
    r.force_after_damping = net_force(m, s, fmax);
    return r;
  }
  // 2. b decays linearly to zero.
  for (std::int64_t j = 0; j < ramp_steps; ++j) {
    damped_step(m, s, st, r.dt, r.b0 * (1.0 - double(j + 1) / double(ramp_steps)));
    if (j % kCheckEvery == 0 && check_collapse()) break;
  }
  r.steps = s.step;
  r.ke_at_damping_off = kinetic_energy(m, s);
  r.force_after_damping = net_force(m, s, fmax);
  if (check_collapse()) return r;

  // 3. The relaxed state becomes the reference; watch it undamped from rest.
  rebase_on_state(m, s);
  r.force_residual = relative_imbalance(m);
  ColumnState w = make_rest_state(m);
  Stepper sw(m, cfg);
  sw.compute_accelerations(w, 1);
  r.watch_time = sch.watch_time;
  const std::int64_t watch_steps = std::llround(sch.watch_time / r.dt);
  for (std::int64_t j = 0; j < watch_steps; ++j) {
    damped_step(m, w, sw, r.dt, 0.0);
    if (j % kCheckEvery == 0) r.ke_watch_max = std::max(r.ke_watch_max, kinetic_energy(m, w));
  }
  r.ke_watch_max = std::max(r.ke_watch_max, kinetic_energy(m, w));
  r.steps += w.step;
  return r;
}

std::string RelaxationReport::summary() const {
  return fmt::format(
      "damped with b0 = {:.3g} for t = {:.4g} ({}, {} row-rigid corrections), then b → 0 over {:.3g} (dt = {:.3g}); net force {:.2e} → {:.2e} of the "
      "largest contact force (rebased: {:.2e}); KE peak {:.3e}, at damping off {:.3e}, undamped watch ({:g}) max {:.3e}; "
      "largest bond change {:.3e} r_c; {}{}{}",
      b0, hold_time, converged ? "converged" : "NOT converged", row_corrections, ramp_time, dt, force_before, force_after_damping,
      force_residual, ke_peak, ke_at_damping_off, watch_time, ke_watch_max, max_bond_change,
      min_void_gap > 1e299 ? std::string("no voids") : fmt::format("smallest void gap {:.4g} r_c", min_void_gap),
      void_closed ? "; A VOID CLOSED" : "", reorganised ? "; THE COLUMN REORGANISED" : "");
}

}  // namespace gp
