#include <catch2/catch.hpp>

#include <cmath>

#include "builder/ground_state.hpp"
#include "helpers.hpp"
#include "model/column.hpp"
#include "stepper/stepper.hpp"

using namespace gp;

namespace {
// Exponents of the issue; a keeps the bottom overlap near 0.02–0.05 (≪ r_c/2).
struct Case {
  double n, a;
};
const Case kCases[] = {{2, 1e4}, {2.5, 1e4}, {3, 1e5}, {6, 1e8}, {10, 1e13}};

// Net force on every free grain, written out here rather than taken from the program's
// ground_state_residual(): each bond of the built column (its stored bond vector d0 = x_b − x_a, the
// geometry under test) pushes its two grains apart with a n δ^(n−1), δ = r_c − |d0|, and gravity pulls
// each grain down with m g. Returns max |net force| / max contact force, summed in long double so the
// sum itself adds no round-off to what is measured.
double net_force_residual(const ColumnModel& m, double n, double a, double g) {
  std::vector<long double> fx(m.grain_count(), 0.0L), fz(m.grain_count(), 0.0L);
  long double fmax = 0;
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const long double dx = m.d0x.empty() ? 0.0L : m.d0x[c], dz = m.d0z[c];
    const long double r = std::sqrt(dx * dx + dz * dz), delta = 1.0L - r;
    if (delta <= 0) continue;
    const long double f = a * n * std::pow(delta, n - 1.0L);
    fmax = std::max(fmax, f);
    fx[m.cb[c]] += f * dx / r, fz[m.cb[c]] += f * dz / r;
    fx[m.ca[c]] -= f * dx / r, fz[m.ca[c]] -= f * dz / r;
  }
  long double worst = 0;
  for (std::size_t i = 0; i < m.grain_count(); ++i) {
    if (m.inv_mass[i] == 0) continue;  // fixed bottom (and voids)
    const long double net = std::hypot(fx[i], fz[i] - m.mass[i] * g);
    worst = std::max(worst, net);
  }
  return double(worst / fmax);
}

// What the net force can be checked to: each bond's overlap δ = r_c − |d0| is formed from a length near 1,
// so it carries a relative error ε/δ (ε = 2.2e-16) and its force (n − 1) ε/δ; the largest absolute error is at
// the largest overlap, so relative to the largest force the check resolves (n − 1) ε / δ_max. Measured (gcc 12
// -O3) in those units: 1D 0.31 … 0.50 (n = 5/2: residual 6.2e-15), 2D 1.2 … 1.7 (n = 2, whose δ_max is only
// 5.7e-4: residual 6.4e-13). The bound is 20 of them — a grain sums up to six bonds, each rounded — which is
// 1e-13 … 1e-11 of the largest force, and still 10 … 1000 times below the ~1e-10 that absolute positions near
// z = 1e4 would allow (physics.md): it is the displacement form's exactness that this checks.
double residual_bound(const ColumnModel& m, double n) {
  const double dmax = *std::max_element(m.delta0.begin(), m.delta0.end());
  return 20.0 * (n - 1.0) * 2.220446e-16 / dmax;
}
}  // namespace

TEST_CASE("1D ground state: net force on every free grain at the round-off of its overlaps, 20 (n−1) ε/δ_max of the largest force") {
  for (auto c : kCases) {
    Scene s = test::scene_with({"physics.n=" + std::to_string(c.n), "physics.a=" + std::to_string(c.a), "column.grains=10000"});
    ColumnModel m = build_chain_1d(s);
    const double r = net_force_residual(m, c.n, c.a, 0.01), bound = residual_bound(m, c.n);
    INFO("n = " << c.n << ": residual " << r << ", bound " << bound << " (" << r / bound * 20 << " (n−1)ε/δ_max)");
    CHECK(r < bound);
    double dmax = *std::max_element(m.delta0.begin(), m.delta0.end());
    CHECK(dmax < 0.1);
  }
}

TEST_CASE("2D ground state: net force on every free grain at the round-off of its overlaps, 20 (n−1) ε/δ_max of the largest force") {
  for (auto c : kCases) {
    Scene s = test::scene_with({"physics.n=" + std::to_string(c.n), "physics.a=" + std::to_string(c.a), "column.dimension=2", "column.width=8",
                                "column.grains=2000", "run.until_depth=1000", "analysis.fit_to=900"});
    ColumnModel m = build_lattice_2d(s);
    const double r = net_force_residual(m, c.n, c.a, 0.01), bound = residual_bound(m, c.n);
    INFO("n = " << c.n << ": residual " << r << ", bound " << bound << " (" << r / bound * 20 << " (n−1)ε/δ_max)");
    CHECK(r < bound);
  }
}

TEST_CASE("2D ground state: the per-bond sum rule a n δ^(n-1) cos θ = g m z / 2 holds row by row") {
  Scene s = test::scene_with({"column.dimension=2", "column.grains=500", "run.until_depth=400", "analysis.fit_to=300"});
  ColumnModel m = build_lattice_2d(s);
  const ContactLaw law{2.5, 1e4};
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    if (m.delta0[c] == 0.0) continue;  // in-row bond
    const int row_up = m.cb[c] / m.width;
    const double rows_above = m.rows - row_up;  // rows carried by this bond, incl. its upper grain's row
    const double cos_t = m.d0z[c] / m.r0[c];
    INFO("row " << row_up << " rel err " << law.force(m.delta0[c]) * cos_t / (0.01 * rows_above / 2.0) - 1);
    REQUIRE(law.force(m.delta0[c]) * cos_t == Approx(0.01 * rows_above / 2.0).epsilon(1e-12));
  }
}

TEST_CASE("2D ground state: row spacing matches the corrected Eq. (4)") {
  Scene s = test::scene_with({"column.dimension=2", "column.grains=500", "run.until_depth=400", "analysis.fit_to=300"});
  ColumnModel m = build_lattice_2d(s);
  for (int r = 0; r + 1 < m.rows; r += 37) {
    double h = m.z0[(r + 1) * m.width] - m.z0[r * m.width];
    // Overlap of the bonds between rows r and r+1.
    double d = m.delta0[m.contact_row_begin[r] + (r >= 1 ? m.width : 0)];
    double dz = std::sqrt(3.0) / 2.0 * (1.0 - std::sqrt(1.0 - 4.0 / 3.0 * (2.0 * d - d * d)));
    CHECK(h == Approx(std::sqrt(3.0) / 2.0 - dz).epsilon(1e-12));
  }
}

TEST_CASE("Prepared state is an exact rest state: one step leaves every grain bitwise at rest") {
  for (int dim : {1, 2}) {
    Scene s = test::scene_with({"column.dimension=" + std::to_string(dim), "column.grains=300", "run.until_depth=200",
                                "analysis.fit_to=150"});
    ColumnModel m = dim == 1 ? build_chain_1d(s) : build_lattice_2d(s);
    ColumnState st = make_rest_state(m);
    Stepper stepper(m, {Method::Verlet, 1e-3, false, 32});
    stepper.prepare(st);
    for (int k = 0; k < 10; ++k) stepper.step(st);
    for (std::size_t i = 0; i < m.grain_count(); ++i) REQUIRE(st.uz[i] == 0.0);
  }
}
