// Independent reference values of the weak-pulse sound speed c0(z), for the tests.
//
// Nothing here calls the program's c0_pristine(), its ContactLaw or its ground-state
// solver: the formulas are written out again from /work/shared/physics.md, so that a
// test comparing the program with them compares two independent calculations.
//
// Units: m = 1 (pristine), r_c = 1 (the contact distance, the grain diameter).
//   V(δ) = a δ^n,  f(δ) = a n δ^(n−1),  k(δ) = df/dδ = a n (n−1) δ^(n−2).
//
// Depth convention. The argument `load` is the number of grains (1D) or rows (2D)
// the contact carries. The contact *below* the grain at depth z carries z + 1 of them
// (physics.md); the program's c0(z) is that of the contact carrying z, i.e. the contact
// *above* the grain at depth z (the one whose lower grain is at depth z). The tests
// check which one the program uses against its built model.
//
//   1D:  a n δ^(n−1) = m g load                        (sum rule, closed form for δ)
//        c0 = sqrt(k(δ)/m)                             grains per unit time
//   2D:  a n δ^(n−1) cos θ = m g load / 2,  sin θ = (r_c/2)/(r_c − δ)   (per bond; solved by bisection)
//        K = 2 (k cos²θ − (f/r) sin²θ),  r = r_c − δ
//        c0 = sqrt(K/m) rows per unit time;  h sqrt(K/m) in distance per time, h = r cos θ.
//   3D:  the same with three bonds below each grain at horizontal distance r_c/√3:
//        a n δ^(n−1) cos θ = m g load / 3,  sin θ = (r_c/√3)/(r_c − δ),  K = 3 (k cos²θ − (f/r) sin²θ).
//
// The long-wave limit of the dispersion relation (long_wave_speed) takes the program's
// prepared column as data — the overlaps δ0, static forces f0 and bond vectors of its
// contacts at one depth — and forms the Bloch dynamical matrix of a uniform segment made
// of those contacts, with the full bond stiffness tensor of a pre-stressed central-force
// contact, and solves it with Eigen. It uses neither formula above.
#pragma once

#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "model/column.hpp"

namespace gp::ref {

struct Law {
  double n = 2.5, a = 1e4;
  double force(double d) const { return a * n * std::pow(d, n - 1.0); }
  double stiffness(double d) const { return a * n * (n - 1.0) * std::pow(d, n - 2.0); }
};

// ---- 1D -----------------------------------------------------------------------------

// Overlap of the contact carrying `load` grains of mass m: δ = (m g load/(a n))^(1/(n−1)).
inline double overlap_1d(const Law& L, double g, double m, double load) {
  return std::pow(m * g * load / (L.a * L.n), 1.0 / (L.n - 1.0));
}

// c0 = sqrt(k/m) with k = a n (n−1) (m g load/(a n))^((n−2)/(n−1)), one pow (not through δ).
inline double c0_1d(const Law& L, double g, double m, double load) {
  const double k = L.a * L.n * (L.n - 1.0) * std::pow(m * g * load / (L.a * L.n), (L.n - 2.0) / (L.n - 1.0));
  return std::sqrt(k / m);
}

// ---- 2D -----------------------------------------------------------------------------

struct Bond2D {
  double delta = 0;  // overlap
  double r = 0;      // bond length r_c − δ
  double sin_t = 0, cos_t = 0;
  double f = 0, k = 0;
  double h = 0;  // row (layer) spacing r cos θ = sqrt(r² − reach²)
};

// Per-bond sum rule of a lattice whose grains rest on `bonds` grains below at horizontal
// distance `reach` (2D: 2 at r_c/2; 3D: 3 at r_c/√3): a n δ^(n−1) cos θ = m g load / bonds,
// sin θ = reach/(1 − δ), solved by bisection (the program uses Newton on the log form). The
// left side is increasing in δ between δ1 = (T/(a n))^(1/(n−1)) (where it is T cos θ < T) and
// δ2 = 2^(1/(n−1)) δ1 (where it is 2 T cos θ > T while cos θ > 1/2, i.e. δ < 1 − 2 reach/√3):
// bisect to the last bit.
inline Bond2D lattice_bond(const Law& L, double g, double m, double load, int bonds, double reach) {
  const double T = m * g * load / bonds;
  auto lhs = [&](double d) {
    const double s = reach / (1.0 - d);
    return L.a * L.n * std::pow(d, L.n - 1.0) * std::sqrt(1.0 - s * s);
  };
  double lo = std::pow(T / (L.a * L.n), 1.0 / (L.n - 1.0)), hi = std::pow(2.0, 1.0 / (L.n - 1.0)) * lo;
  if (!(lhs(lo) <= T && lhs(hi) >= T)) throw std::domain_error("lattice_bond: root not bracketed (overlap too large)");
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (lhs(mid) < T ? lo : hi) = mid;
  }
  Bond2D b;
  b.delta = std::fabs(lhs(lo) - T) <= std::fabs(lhs(hi) - T) ? lo : hi;
  b.r = 1.0 - b.delta;
  b.sin_t = reach / b.r;
  b.cos_t = std::sqrt(1.0 - b.sin_t * b.sin_t);
  b.f = L.force(b.delta);
  b.k = L.stiffness(b.delta);
  b.h = std::sqrt(b.r * b.r - reach * reach);
  return b;
}

inline Bond2D bond_2d(const Law& L, double g, double m, double load) { return lattice_bond(L, g, m, load, 2, 0.5); }
inline Bond2D bond_3d(const Law& L, double g, double m, double load) {
  return lattice_bond(L, g, m, load, 3, 1.0 / std::sqrt(3.0));
}

// Vertical stiffness of one bond for a plane wave: the zz component of the bond tensor
// k n̂n̂ − (f/r)(I − n̂n̂) with n̂ = (sin θ, cos θ).
inline double vertical_bond_stiffness(const Bond2D& b, bool tangential = true) {
  return b.k * b.cos_t * b.cos_t - (tangential ? b.f / b.r * b.sin_t * b.sin_t : 0.0);
}

// c0 in rows per unit time; `tangential = false` drops the pre-stress term −(f/r) sin²θ
// (the value a program without it would give; the tests use it to show they can tell).
inline double c0_2d(const Law& L, double g, double m, double load, bool tangential = true) {
  const Bond2D b = bond_2d(L, g, m, load);
  return std::sqrt(2.0 * vertical_bond_stiffness(b, tangential) / m);
}

// c0 in layers per unit time of a 3D fcc/hcp column (three bonds below each grain).
inline double c0_3d(const Law& L, double g, double m, double load) {
  const Bond2D b = bond_3d(L, g, m, load);
  return std::sqrt(3.0 * vertical_bond_stiffness(b) / m);
}

// ---- The bond stiffness tensor --------------------------------------------------------

// A central-force contact from a to b with bond vector d = x_b − x_a, |d| = r, force on b
// F = f(δ) n̂ (repulsive), δ = r_c − r. For a relative displacement du = u_b − u_a,
//   dF = −k (n̂·du) n̂ + (f/r) (du − n̂ (n̂·du))      (dr = n̂·du, dn̂ = (du − n̂(n̂·du))/r)
// so the restoring stiffness (dF = −S du) is S = k n̂n̂ − (f/r)(I − n̂n̂): a compressed
// contact is softened across the bond. S_zz = k cos²θ − (f/r) sin²θ.
// `tangential = false` keeps k n̂n̂ only (a contact without the pre-stress term).
inline Eigen::Matrix2d bond_tensor(double k, double f, double dx, double dz, bool tangential = true) {
  const double r = std::hypot(dx, dz);
  const Eigen::Vector2d nh(dx / r, dz / r);
  const Eigen::Matrix2d P = nh * nh.transpose();
  return k * P - (tangential ? f / r : 0.0) * (Eigen::Matrix2d::Identity() - P);
}

// ---- Long-wave limit of the dispersion relation of the prepared column ----------------

struct LongWave {
  double c_rows = 0;      // c0 = lim ω/q, rows (grains) per unit time
  double c_distance = 0;  // the same in distance per unit time: ω / (q/h), h = row spacing
  double h = 0;           // row spacing of the segment (vertical extent of its bonds)
  double overlap = 0;     // |<plane wave | eigenvector>|² of the chosen mode (1: whole rows move alone)
  double c_q = 0, c_q2 = 0;  // ω/q at q and q/2 (before the Richardson step)
  int contacts = 0;       // contacts of the layer used
};

// ω²(q) of the vertical whole-row mode at Bloch wavevector q (radians per row) of a
// uniform segment built from the contacts of `m` whose lower grain is in row `row`
// (the layer carrying depth_of_row(row) rows). Cell = that row (W grains, periodic in x);
// the row above is the cell translated by the lattice vector T = the first layer bond's
// (d0x, d0z), so each layer contact a → b couples cell grain a with the cell image of b
// with phase e^{iq}. In-row contacts of the row (zero force at rest) enter with phase 1.
// Stiffness per contact: k(δ0) from the written-out law and the model's f0, bond vector.
inline double plane_wave_omega2(const ColumnModel& m, const Law& L, int row, double q, double* overlap, int* contacts,
                                bool tangential = true) {
  const int W = m.width;
  const int dof = m.dimension == 1 ? 1 : 2;
  const int nd = dof * W;
  Eigen::MatrixXcd D = Eigen::MatrixXcd::Zero(nd, nd);
  const std::complex<double> phase = std::polar(1.0, q);
  const int a0 = m.contact_row_begin[row], a1 = m.contact_row_begin[row + 1];
  double Tx = 0;
  bool have_T = false;
  for (int c = a0; c < a1; ++c)
    if (m.cb[c] / W == row + 1) {
      Tx = m.d0x[c];
      have_T = true;
      break;
    }
  if (!have_T) throw std::logic_error("plane_wave_omega2: no contacts to the row above");
  auto cell_of = [&](int grain) -> int {  // column of the cell grain whose image is `grain`
    if (grain / W == row) return grain % W;
    for (int j = 0; j < W; ++j) {
      double dx = m.x0[grain] - Tx - m.x0[row * W + j];
      dx -= m.box_width * std::round(dx / m.box_width);
      if (std::fabs(dx) < 1e-9) return j;
    }
    throw std::logic_error("plane_wave_omega2: row above is not a translate of the row");
  };
  int used = 0;
  for (int c = a0; c < a1; ++c) {
    const int a = m.ca[c], b = m.cb[c];
    const bool up = b / W == row + 1;
    if (!up && b / W != row) continue;
    const int ia = a % W, ib = cell_of(b);
    const std::complex<double> p = up ? phase : 1.0;
    const double k = m.delta0[c] > 0 ? L.stiffness(m.delta0[c]) : 0.0;
    Eigen::Matrix2d S;
    if (dof == 1) S << 0, 0, 0, k;
    else S = bond_tensor(k, m.f0[c], m.d0x[c], m.d0z[c], tangential);
    // Energy ½ (u_b p − u_a)^H S (u_b p − u_a), the mass-weighted Hermitian matrix of it
    // (masses of the cell's grains: the segment is this row repeated).
    const double wa = 1.0 / std::sqrt(m.mass[row * W + ia]), wb = 1.0 / std::sqrt(m.mass[row * W + ib]);
    for (int i = 0; i < dof; ++i)
      for (int j = 0; j < dof; ++j) {
        const double s = dof == 1 ? S(1, 1) : S(i, j);
        D(dof * ia + i, dof * ia + j) += s * wa * wa;
        D(dof * ib + i, dof * ib + j) += s * wb * wb;
        D(dof * ia + i, dof * ib + j) -= s * p * wa * wb;
        D(dof * ib + i, dof * ia + j) -= s * std::conj(p) * wa * wb;
      }
    ++used;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(D);
  Eigen::VectorXcd v = Eigen::VectorXcd::Zero(nd);  // whole rows moving vertically
  for (int j = 0; j < W; ++j) v(dof * j + dof - 1) = 1.0 / std::sqrt(double(W));
  int best = 0;
  double best_ov = -1;
  for (int e = 0; e < nd; ++e) {
    const double ov = std::norm(v.dot(es.eigenvectors().col(e)));
    if (ov > best_ov) best_ov = ov, best = e;
  }
  if (overlap) *overlap = best_ov;
  if (contacts) *contacts = used;
  return es.eigenvalues()(best);
}

// c0 = lim_{q→0} ω(q)/q. ω/q = c0 (1 + O(q²)); the Richardson step (4 c(q/2) − c(q))/3
// cancels the q² term. The tests measure the error of this against q.
inline LongWave long_wave_speed(const ColumnModel& m, const Law& L, int depth, double q = 0.01, bool tangential = true) {
  const int row = m.row_of_depth(depth);
  LongWave out;
  double ov1 = 0, ov2 = 0;
  out.c_q = std::sqrt(plane_wave_omega2(m, L, row, q, &ov1, &out.contacts, tangential)) / q;
  out.c_q2 = std::sqrt(plane_wave_omega2(m, L, row, q / 2, &ov2, nullptr, tangential)) / (q / 2);
  out.overlap = std::min(ov1, ov2);
  out.c_rows = (4.0 * out.c_q2 - out.c_q) / 3.0;
  const int c = m.contact_row_begin[row] + (m.dimension == 2 && row >= 1 ? m.width : 0);  // first layer bond
  out.h = m.d0z[c];
  out.c_distance = out.c_rows * out.h;
  return out;
}

}  // namespace gp::ref
