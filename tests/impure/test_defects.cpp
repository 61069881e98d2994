#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "../reference/c0_reference.hpp"
#include "builder/defects.hpp"
#include "builder/ground_state.hpp"
#include "helpers.hpp"

using namespace gp;
using gp::test::scene_with;

namespace {
bool bonded(const ColumnModel& m, int a, int b) {
  for (std::size_t c = 0; c < m.contact_count(); ++c)
    if ((m.ca[c] == a && m.cb[c] == b) || (m.ca[c] == b && m.cb[c] == a)) return true;
  return false;
}
}  // namespace

TEST_CASE("Void sites: ε·W·(H−4) of them, one per block of rows, none touching, none in the top 3 or the fixed row") {
  Scene s = scene_with({"column.dimension=2", "column.width=8", "column.grains=200", "run.until_depth=150",
                        "analysis.fit_to=120", "defects.void_fraction=0.125", "defects.seed=3"});
  ColumnModel p = build_lattice_2d(s);
  const int n = void_count(s);
  CHECK(n == int(std::lround(0.125 * 8 * (200 - 1 - 3))));
  auto sites = choose_void_sites(p, n, s.defects.seed);
  REQUIRE(int(sites.size()) == n);
  std::set<int> rows;
  for (int v : sites) {
    const int r = v / 8;
    CHECK(r >= 1);
    CHECK(r <= 200 - 1 - 3);
    rows.insert(r);
  }
  CHECK(int(rows.size()) == n);  // ε = 1/W: exactly one per row
  for (std::size_t i = 0; i < sites.size(); ++i)
    for (std::size_t j = i + 1; j < sites.size(); ++j) CHECK_FALSE(bonded(p, sites[i], sites[j]));
  CHECK(choose_void_sites(p, n, 3) == sites);   // a seed gives the same column
  CHECK(choose_void_sites(p, n, 4) != sites);
}

// A row holds one void per 8 of its grains (scene.cpp): a 16-wide column reaches ε = 12.5 % with two per row.
TEST_CASE("Void sites in a 16-wide column at ε = 12.5 %: two in every row, none touching, and a 12-wide one holds one per row") {
  Scene s = scene_with({"column.dimension=2", "column.width=16", "column.grains=200", "run.until_depth=150",
                        "analysis.fit_to=120", "defects.void_fraction=0.125", "defects.seed=5"});
  ColumnModel p = build_lattice_2d(s);
  const int n = void_count(s);
  CHECK(n == 2 * (200 - 1 - 3));
  auto sites = choose_void_sites(p, n, s.defects.seed);
  REQUIRE(int(sites.size()) == n);
  std::vector<int> per_row(200, 0);
  for (int v : sites) per_row[v / 16]++;
  for (int r = 1; r <= 200 - 1 - 3; ++r) CHECK(per_row[r] == 2);
  for (std::size_t i = 0; i < sites.size(); ++i)
    for (std::size_t j = i + 1; j < sites.size(); ++j) CHECK_FALSE(bonded(p, sites[i], sites[j]));
  CHECK_THROWS_AS(scene_with({"column.dimension=2", "column.width=12", "column.grains=200", "run.until_depth=150",
                              "analysis.fit_to=120", "defects.void_fraction=0.1"}),
                  SceneError);
  CHECK_NOTHROW(scene_with({"column.dimension=2", "column.width=12", "column.grains=200", "run.until_depth=150",
                            "analysis.fit_to=120", "defects.void_fraction=0.0833"}));
}

TEST_CASE("Relaxed void column (ε = 12.5 %) is a metastable rest state: voids kept, net force ≤ 1e-9, residual KE negligible") {
  Scene s = scene_with({"column.dimension=2", "column.width=8", "column.grains=200", "run.until_depth=150",
                        "analysis.fit_to=120", "defects.void_fraction=0.125"});
  DefectiveColumn dc = build_defective_column(s);
  const auto& r = dc.report.relaxation;
  INFO(r.summary());
  CHECK(dc.report.relaxed);
  CHECK(r.converged);
  CHECK(r.force_residual < 1e-9);
  // A weak pulse (v = 0.01 on 8 grains) carries 4e-4; the relaxed column's own motion is ~1e-17 (measured).
  CHECK(r.ke_watch_max < 1e-6 * 4e-4);
  CHECK_FALSE(r.void_closed);
  CHECK_FALSE(r.reorganised);
  CHECK(r.min_void_gap > 0.5);  // unbonded neighbours of a void stay ≥ 1.5 r_c apart (lattice: √3 and 2)
  // Contacts to removed grains are gone: 6 per void (no two voids touch).
  const ColumnModel p = build_lattice_2d(s);
  CHECK(dc.model.contact_count() == p.contact_count() - 6 * dc.report.voids);
  for (std::size_t c = 0; c < dc.model.contact_count(); ++c) {
    CHECK(dc.model.present[dc.model.ca[c]]);
    CHECK(dc.model.present[dc.model.cb[c]]);
  }
  // The stored residual is the whole static imbalance of the new reference.
  CHECK(ground_state_residual(dc.model) == Approx(relative_imbalance(dc.model)).margin(1e-15));
  CHECK(dc.report.void_fraction == Approx(0.125 * 196.0 / 199.0).epsilon(0.01));
}

TEST_CASE("After the relaxation each void sits in its hole: at its row's mean height, midway between its row neighbours") {
  // The rows settle during the relaxation (more near the top of a deep column); a void has no
  // mass to move with them, so the builder carries it along with its row.
  Scene s = scene_with({"column.dimension=2", "column.width=8", "column.grains=500", "run.until_depth=400",
                        "analysis.fit_to=300", "defects.void_fraction=0.125"});
  DefectiveColumn dc = build_defective_column(s);
  const ColumnModel& m = dc.model;
  const int W = m.width;
  double worst_z = 0, worst_x = 0;
  for (int r = 1; r < m.rows; ++r) {
    double zsum = 0;
    int n = 0;
    for (int j = 0; j < W; ++j)
      if (m.present[r * W + j]) zsum += m.z0[r * W + j], ++n;
    for (int j = 0; j < W; ++j) {
      const int v = r * W + j;
      if (m.present[v]) continue;
      worst_z = std::max(worst_z, std::fabs(m.z0[v] - zsum / n));
      // Row neighbours (periodic): no two voids touch, so both are present.
      const int left = r * W + (j + W - 1) % W, right = r * W + (j + 1) % W;
      double xl = m.x0[left], xr = m.x0[right];
      if (j == 0) xl -= m.box_width;
      if (j == W - 1) xr += m.box_width;
      worst_x = std::max(worst_x, std::fabs(m.x0[v] - 0.5 * (xl + xr)));
    }
  }
  INFO("worst height offset " << worst_z << ", worst sideways offset " << worst_x);
  // Bonds change by ≤ 0.02 r_c in the relaxation (measured): a void in its hole is within that.
  CHECK(worst_z < 0.02);
  CHECK(worst_x < 0.02);
}

TEST_CASE("A void fraction the column cannot hold is refused with an error naming defects.void_fraction") {
  // Soft grains (a = 10): arches over the voids collapse under the damped relaxation.
  Scene s = scene_with({"column.dimension=2", "column.width=8", "column.grains=100", "run.until_depth=60",
                        "analysis.fit_from=10", "analysis.fit_to=50", "physics.a=10", "defects.void_fraction=0.125"});
  try {
    build_defective_column(s);
    FAIL("a collapsing column was accepted");
  } catch (const SceneError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("defects.void_fraction") != std::string::npos);
    CHECK(what.find("cannot hold") != std::string::npos);
  }
}

TEST_CASE("Mass defects a soft 3D column cannot carry at rest are refused naming defects.mass_fraction, not as voids") {
  // n = 6 at a = 1e4: bottom overlaps of 0.07 r_c; heavy grains make the layers slide (bonds change by > 0.25 r_c).
  Scene s = scene_with({"column.dimension=3", "column.width=8", "column.breadth=8", "column.grains=40", "physics.n=6",
                        "run.until_depth=10", "analysis.fit_from=2", "analysis.fit_to=8", "defects.mass_fraction=0.3",
                        "defects.mass_ratio=2"});
  try {
    build_defective_column(s);
    FAIL("a reorganising column was accepted");
  } catch (const SceneError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("key 'defects.mass_fraction'") != std::string::npos);
    CHECK(what.find("cannot carry its mass defects") != std::string::npos);
    CHECK(what.find("cannot hold") == std::string::npos);  // the void-fraction wording
    CHECK(what.find("nan") == std::string::npos);
  }
}

TEST_CASE("1D mass defects: the sum rule with per-grain masses is exact, with the fraction and m̄ asked for") {
  Scene s = scene_with({"column.grains=3001", "run.until_depth=2000", "defects.mass_fraction=0.3", "defects.mass_ratio=3"});
  DefectiveColumn dc = build_defective_column(s);
  CHECK_FALSE(dc.report.relaxed);
  CHECK(dc.report.mass_defects == 900);  // round(0.3 × 3000 free grains)
  CHECK(dc.report.mean_mass == Approx(1.0 + 0.3 * 2.0).epsilon(1e-12));
  CHECK(ground_state_residual(dc.model) < 1e-13);
}

TEST_CASE("2D mass defects relax to rest (no voids, all contacts kept) and report m̄") {
  Scene s = scene_with({"column.dimension=2", "column.width=8", "column.grains=150", "run.until_depth=100",
                        "analysis.fit_from=10", "analysis.fit_to=80", "defects.mass_fraction=0.5", "defects.mass_ratio=0.5"});
  DefectiveColumn dc = build_defective_column(s);
  INFO(dc.report.relaxation.summary());
  CHECK(dc.report.relaxed);
  CHECK(dc.report.relaxation.converged);
  CHECK(dc.report.relaxation.force_residual < 1e-9);
  CHECK(dc.report.mean_mass == Approx(0.75).epsilon(1e-3));
  CHECK(dc.model.contact_count() == build_lattice_2d(s).contact_count());
}

// Eq. (18): c0 of a column with mass defects is that of a pristine column of grains of the
// mean mass m̄. The reference is physics.md's formula written out (tests/reference), not the
// program's c0_pristine; both are closed forms (2D: one root of the per-bond sum rule), so they
// agree to round-off (measured ≤ 1.1e-15 in test_c0_reference.cpp): 1e-12. For n = 5/2 the 1D
// c0 = sqrt(k(δ(m̄ g z))/m̄) ∝ m̄^(1/6 − 1/2) = m̄^(−1/3) exactly: the pristine value (m = 1) is
// 12.6 % away at m̄ = 1.5, and the 2D one (m̄ = 0.75) 10 % the other way.
TEST_CASE("A Simulation with mass defects uses m̄ in c0 (Eq. 18): the reference c0 of grains of mass m̄ to 1e-12, m̄^(−1/3) times the pristine one in 1D") {
  const ref::Law L{2.5, 1e4};
  Scene s = scene_with({"column.grains=1001", "run.until_depth=900", "analysis.fit_to=800", "defects.mass_fraction=0.5",
                        "defects.mass_ratio=2"});
  Simulation sim(s);
  const double mbar = sim.defects().mean_mass;
  CHECK(mbar == Approx(1.5).epsilon(1e-12));
  for (double z : {10.0, 100.0, 500.0, 999.0}) {
    INFO("1D z = " << z);
    CHECK(std::fabs(sim.c0_at_depth(z) / ref::c0_1d(L, 0.01, mbar, z) - 1) < 1e-12);
    CHECK(std::fabs(sim.c0_at_depth(z) / (std::pow(mbar, -1.0 / 3.0) * ref::c0_1d(L, 0.01, 1.0, z)) - 1) < 1e-12);
  }
  Scene s2 = scene_with({"column.dimension=2", "column.width=8", "column.grains=150", "run.until_depth=100",
                         "analysis.fit_from=10", "analysis.fit_to=80", "defects.mass_fraction=0.5", "defects.mass_ratio=0.5"});
  Simulation sim2(s2);
  const double mbar2 = sim2.defects().mean_mass;
  CHECK(mbar2 == Approx(0.75).epsilon(1e-3));
  for (double z : {10.0, 100.0, 148.0}) {
    INFO("2D z = " << z << ", m̄ = " << mbar2);
    CHECK(std::fabs(sim2.c0_at_depth(z) / ref::c0_2d(L, 0.01, mbar2, z) - 1) < 1e-12);
    CHECK(std::fabs(sim2.c0_at_depth(z) / ref::c0_2d(L, 0.01, 1.0, z) - 1) > 0.05);
  }
}
