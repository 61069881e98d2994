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
}  // namespace

TEST_CASE("1D ground state: net force on every free grain below 1e-9 of the largest contact force") {
  for (auto c : kCases) {
    Scene s = test::scene_with({"physics.n=" + std::to_string(c.n), "physics.a=" + std::to_string(c.a), "column.grains=10000"});
    ColumnModel m = build_chain_1d(s);
    INFO("n = " << c.n);
    CHECK(ground_state_residual(m) < 1e-9);
    double dmax = *std::max_element(m.delta0.begin(), m.delta0.end());
    CHECK(dmax < 0.1);
  }
}

TEST_CASE("2D ground state: net force on every free grain below 1e-9 of the largest contact force") {
  for (auto c : kCases) {
    Scene s = test::scene_with({"physics.n=" + std::to_string(c.n), "physics.a=" + std::to_string(c.a), "column.dimension=2", "column.width=8",
                                "column.grains=2000", "run.until_depth=1000", "analysis.fit_to=900"});
    ColumnModel m = build_lattice_2d(s);
    INFO("n = " << c.n);
    CHECK(ground_state_residual(m) < 1e-9);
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
