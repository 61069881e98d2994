// The program's c0(z) against independent references (tests/reference/c0_reference.hpp):
// the formula of physics.md written out again, and the long-wave limit of the dispersion
// relation of the prepared column (Eigen on the static contact stiffnesses).
//
// Depth convention (physics.md): the contact *below* the grain at depth z carries z + 1
// grains (rows). The program's c0(z) is that of the contact carrying z: the contact
// *above* the grain at depth z, whose lower grain is at depth z. Checked below against
// the built model.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../reference/c0_reference.hpp"
#include "builder/ground_state.hpp"
#include "helpers.hpp"
#include "run/simulation.hpp"
#include "stepper/bond_force.hpp"

using namespace gp;

namespace {
struct Case {
  double n, a;
};
// As in test_ground_state.cpp: a keeps the deepest overlap near 0.02–0.05 (≪ r_c/2).
const Case kCases[] = {{2.5, 1e4}, {3, 1e5}, {6, 1e8}};
const int kDepths[] = {1, 10, 100, 300, 1000, 3000};
constexpr int kRows = 3001;  // deepest tested layer (depth 3000) is the one on the fixed row
constexpr double kG = 0.01;

Scene column(int dim, const Case& c, int grains = kRows) {
  return test::scene_with({"column.dimension=" + std::to_string(dim), "column.width=8", "column.grains=" + std::to_string(grains),
                           "physics.n=" + std::to_string(c.n), "physics.a=" + std::to_string(c.a),
                           "run.until_depth=" + std::to_string(grains / 2), "analysis.fit_to=" + std::to_string(grains / 4)});
}
ColumnModel build(int dim, const Case& c) { return dim == 1 ? build_chain_1d(column(1, c)) : build_lattice_2d(column(2, c)); }
double ref_c0(int dim, const ref::Law& L, double m, double load, bool tangential = true) {
  return dim == 1 ? ref::c0_1d(L, kG, m, load) : ref::c0_2d(L, kG, m, load, tangential);
}
double rel(double x, double y) { return std::fabs(x / y - 1.0); }
// First layer contact (lower grain in `row`, upper grain in row + 1): 2D rows ≥ 1 list their W in-row contacts first.
int layer_contact(const ColumnModel& m, int row) {
  return m.contact_row_begin[row] + (m.dimension == 2 && row >= 1 ? m.width : 0);
}
}  // namespace

// Both sides are closed forms (2D: one scalar root of the per-bond sum rule, bisection here,
// Newton on the log form in the program) evaluated in double precision: they agree to a few
// ulp times the condition number of c0 in δ ((n − 2)/2 ≤ 2), i.e. ~1e-15 (measured: ≤ 1.1e-15
// over these 36 cases). 1e-12 leaves a factor 1000 for other compilers and libms, and is
// still 4e6 times below the smallest effect tested elsewhere in this file (the 2D
// tangential term at z = 1: 4.2e-6).
TEST_CASE("c0(z) written out from physics.md: c0_pristine and Simulation::c0_at_depth equal it to 1e-12 (1D and 2D, n = 5/2, 3 and 6, z = 1…3000)") {
  double worst = 0;
  for (auto cs : kCases) {
    const ref::Law L{cs.n, cs.a};
    const ContactLaw law{cs.n, cs.a};
    for (int dim : {1, 2}) {
      Simulation sim(column(dim, cs));
      for (int z : kDepths) {
        INFO("n = " << cs.n << ", dim " << dim << ", z = " << z);
        const double r = ref_c0(dim, L, 1.0, z);
        if (dim == 2) {  // the reference's own root: the per-bond sum rule to round-off
          const ref::Bond2D b = ref::bond_2d(L, kG, 1.0, z);
          CHECK(rel(L.force(b.delta) * b.cos_t, kG * z / 2.0) < 1e-14);
        }
        const double e1 = rel(c0_pristine(dim, law, kG, 1.0, z), r), e2 = rel(sim.c0_at_depth(z), r);
        CHECK(e1 < 1e-12);
        CHECK(e2 < 1e-12);
        worst = std::max({worst, e1, e2});
      }
    }
  }
  std::printf("c0 reference: max |c0_program/c0_reference − 1| = %.2e\n", worst);
}

TEST_CASE("Depth convention: the program's c0(z) is that of the contact carrying z grains (rows), the one above the grain at depth z, not z + 1") {
  for (auto cs : kCases) {
    const ref::Law L{cs.n, cs.a};
    const ContactLaw law{cs.n, cs.a};
    for (int dim : {1, 2}) {
      const ColumnModel m = build(dim, cs);
      for (int z : kDepths) {
        INFO("n = " << cs.n << ", dim " << dim << ", z = " << z);
        // The built model: the contact whose lower grain is at depth z carries z grains (rows).
        const int c = layer_contact(m, m.row_of_depth(z));
        REQUIRE(m.depth_of_row(m.ca[c] / m.width) == z);
        REQUIRE(m.depth_of_row(m.cb[c] / m.width) == z - 1);
        const double carried = dim == 1 ? m.f0[c] / kG : 2.0 * m.f0[c] * m.d0z[c] / m.r0[c] / kG;
        CHECK(carried == Approx(double(z)).epsilon(1e-12));
        // c0(z) is that load, and a load of z + 1 is far outside the 1e-12 agreement
        // (1/(z+1) in the load: ≥ 5.5e-5 in c0 at z = 3000 for n = 5/2).
        const double c0 = c0_pristine(dim, law, kG, 1.0, z);
        CHECK(rel(c0, ref_c0(dim, L, 1.0, z)) < 1e-12);
        CHECK(rel(c0, ref_c0(dim, L, 1.0, z + 1)) > 1e-5);
        // And it is the stiffness of that contact: 1D sqrt(k(δ0)/m), 2D from its bond.
        const double k = L.stiffness(m.delta0[c]);
        const double s = m.d0x[c] / m.r0[c], co = m.d0z[c] / m.r0[c];
        const double c_contact = dim == 1 ? std::sqrt(k) : std::sqrt(2.0 * (k * co * co - m.f0[c] / m.r0[c] * s * s));
        CHECK(rel(c0, c_contact) < 1e-12);
      }
    }
  }
}

// The pre-stress term changes the 2D c0 by 4.2e-6 (z = 1, n = 5/2) … 1.2e-3 (z = 3000, n = 6)
// (measured); the agreement above is ~1e-15. A program without the term fails by > 10× the
// tolerance everywhere (by 4e6× at the least).
TEST_CASE("2D c0 includes the pre-stress term −(f/r) sin²θ: the program is within 1e-12 of the reference, which moves by ≥ 1e-6 without the term") {
  const double tol = 1e-12;
  double smallest = 1;
  for (auto cs : kCases) {
    const ref::Law L{cs.n, cs.a};
    const ContactLaw law{cs.n, cs.a};
    for (int z : kDepths) {
      const double prog = c0_pristine(2, law, kG, 1.0, z);
      const double with = ref::c0_2d(L, kG, 1.0, z), without = ref::c0_2d(L, kG, 1.0, z, false);
      INFO("n = " << cs.n << ", z = " << z << ": program/with − 1 = " << prog / with - 1 << ", program/without − 1 = " << prog / without - 1);
      CHECK(rel(prog, with) < tol);
      CHECK(rel(prog, without) > 10 * tol);
      smallest = std::min(smallest, rel(with, without));
    }
  }
  std::printf("2D tangential term: smallest effect on c0 %.2e (z = 1..3000, n = 5/2, 3, 6)\n", smallest);
  CHECK(smallest > 1e-6);
}

// Central differences with step 1e-5 δ0 of the stepper's own bond force (the function every
// kernel integrates) give the tensor to 1.3e-10 of its norm (measured; truncation ∝ step²:
// 1.3e-8 at 1e-4 δ0, 1.3e-6 at 1e-3 δ0; round-off takes over below 1e-6 δ0). 1e-9 is 7×
// that; the (f/r)(I − n̂n̂) part is ≥ 2.5e-5 of the norm (z = 1, n = 5/2), so a kernel
// without it (or with the opposite sign) fails by 2.5e4× the tolerance.
TEST_CASE("Bond stiffness tensor: the integrator's bond force linearises to k n̂n̂ − (f/r)(I − n̂n̂) (1e-9), whose zz part is k cos²θ − (f/r) sin²θ") {
  double worst = 0, smallest_term = 1;
  for (auto cs : kCases) {
    const ref::Law L{cs.n, cs.a};
    const ColumnModel m = build(2, cs);
    for (int z : kDepths) {
      const int row = m.row_of_depth(z);
      const ref::Bond2D b = ref::bond_2d(L, kG, 1.0, z);
      for (int c = layer_contact(m, row), c_end = c + 2; c < c_end; ++c) {  // both bonds of a grain (n̂ = (±sin θ, cos θ))
        INFO("n = " << cs.n << ", z = " << z << ", contact " << c);
        const Eigen::Matrix2d S = ref::bond_tensor(L.stiffness(m.delta0[c]), m.f0[c], m.d0x[c], m.d0z[c]);
        const Eigen::Matrix2d S0 = ref::bond_tensor(L.stiffness(m.delta0[c]), m.f0[c], m.d0x[c], m.d0z[c], false);
        const double eps = 1e-5 * m.delta0[c];
        Eigen::Matrix2d Sfd;
        dispatch_force_law(m.law, [&](const auto& law) {
          for (int j = 0; j < 2; ++j) {
            double fxp, fzp, fxm, fzm;
            const double dx = j == 0 ? eps : 0, dz = j == 1 ? eps : 0;
            kernel::bond_force(law, m.d0x[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0z[c], dx, dz, fxp, fzp);
            kernel::bond_force(law, m.d0x[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0z[c], -dx, -dz, fxm, fzm);
            Sfd(0, j) = -(fxp - fxm) / (2 * eps);  // dF_b = −S du, du = u_b − u_a
            Sfd(1, j) = -(fzp - fzm) / (2 * eps);
          }
          return 0;
        });
        const double e = (Sfd - S).norm() / S.norm();
        CHECK(e < 1e-9);
        CHECK((Sfd - S0).norm() / S.norm() > 10 * 1e-9);
        worst = std::max(worst, e);
        smallest_term = std::min(smallest_term, (S - S0).norm() / S.norm());
        // S_zz of the prepared bond is physics.md's vertical stiffness of the reference bond.
        CHECK(rel(S(1, 1), ref::vertical_bond_stiffness(b)) < 1e-12);
        CHECK(rel(Sfd(1, 1), ref::vertical_bond_stiffness(b)) < 1e-9);
      }
    }
  }
  std::printf("bond tensor: max |S_fd − S|/|S| = %.2e; smallest (f/r)(I − n̂n̂) part %.2e of |S|\n", worst, smallest_term);
}

// The whole-row vertical mode of a uniform segment (the layer carrying z rows, repeated) has
// ω(q) = sqrt(2 S_zz/m)·2 sin(q/2): the nearest-row lattice's dispersion. So ω/q = c0 (1 − q²/24
// + q⁴/1920 …); at q = 0.01, with one Richardson step against q/2, the truncation left is
// c0 q⁴/7680 = 1.3e-12, and the eigenvalue round-off (ε ‖D‖ ≈ 2e-16 · 8k against ω² ≈ 2k q²/4)
// is ~1e-11 relative (measured: max 1.1e-11 over 36 cases; 2.3e-11 at q = 0.02, where the q⁴
// term 2.1e-11 dominates; 7e-10 at q = 0.001, round-off). 1e-10 is 9× the measured worst, and
// 4e4 times below the smallest tangential effect (4.2e-6): the eigen-solve sees the term.
TEST_CASE("Long-wave limit of the dispersion relation of the prepared column (Eigen, one-row Bloch cell) equals c0(z) to 1e-10 in 1D and 2D, with and without the tangential term") {
  const double tol = 1e-10;
  double worst = 0;
  for (auto cs : kCases) {
    const ref::Law L{cs.n, cs.a};
    const ContactLaw law{cs.n, cs.a};
    for (int dim : {1, 2}) {
      const ColumnModel m = build(dim, cs);
      for (int z : kDepths) {
        INFO("n = " << cs.n << ", dim " << dim << ", z = " << z);
        const ref::LongWave lw = ref::long_wave_speed(m, L, z, 0.01);
        CHECK(lw.contacts == (dim == 1 ? 1 : (z == kRows - 1 ? 2 * m.width : 3 * m.width)));  // fixed row: no in-row contacts
        CHECK(lw.overlap > 1 - 1e-12);  // whole rows move alone: an exact eigenvector (mirror symmetry)
        const double formula = ref_c0(dim, L, 1.0, z);
        const double e = rel(lw.c_rows, formula);
        CHECK(e < tol);
        CHECK(rel(lw.c_rows, c0_pristine(dim, law, kG, 1.0, z)) < tol);
        worst = std::max(worst, e);
        // Distance per time: h sqrt(K/m), h the row spacing of that layer.
        const double h = dim == 1 ? 1.0 - ref::overlap_1d(L, kG, 1.0, z) : ref::bond_2d(L, kG, 1.0, z).h;
        CHECK(rel(lw.h, h) < 1e-12);
        if (dim == 2) {
          const ref::LongWave lw0 = ref::long_wave_speed(m, L, z, 0.01, false);
          CHECK(rel(lw0.c_rows, ref_c0(2, L, 1.0, z, false)) < tol);
          CHECK(rel(lw.c_rows, ref_c0(2, L, 1.0, z, false)) > 10 * tol);
        }
        if (cs.n == 2.5 && (z == 100 || z == 3000))
          std::printf("long wave n = 5/2 %dD z = %d: c0 = %.10f rows/time (formula %.10f), %.10f per unit time\n", dim, z, lw.c_rows, formula,
                      lw.c_distance);
      }
    }
  }
  std::printf("long wave: max |c_eigen/c_formula − 1| = %.2e\n", worst);
}

TEST_CASE("Whole-row branch of the prepared column's dispersion relation: ω(q) = 2 c0 sin(q/2) up to the zone edge (1e-12)") {
  for (auto cs : kCases) {
    const ref::Law L{cs.n, cs.a};
    for (int dim : {1, 2}) {
      const ColumnModel m = build(dim, cs);
      for (int z : {10, 1000}) {
        const double c0 = ref_c0(dim, L, 1.0, z);
        for (double q : {0.3, 1.0, 2.0, 3.14159}) {
          double ov = 0;
          const double w = std::sqrt(ref::plane_wave_omega2(m, L, m.row_of_depth(z), q, &ov, nullptr));
          INFO("n = " << cs.n << ", dim " << dim << ", z = " << z << ", q = " << q);
          CHECK(ov > 1 - 1e-12);
          CHECK(rel(w, 2 * c0 * std::sin(q / 2)) < 1e-12);
        }
      }
    }
  }
}
