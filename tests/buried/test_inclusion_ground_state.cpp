// The column an inclusion is built into: which grains it takes, their masses, and the ground state they sit in.
#include <catch2/catch.hpp>

#include <cmath>

#include "builder/defects.hpp"
#include "builder/ground_state.hpp"
#include "reference/c0_reference.hpp"
#include "scene/scene.hpp"

using namespace gp;

namespace {

Scene scene(std::vector<std::string> overrides) { return parse_scene(default_scene_text(), "<test>", overrides); }

}  // namespace

TEST_CASE("A 1D inclusion of radius r is the 2r + 1 grains around its depth, and every contact carries the weight above it exactly") {
  const Scene s = scene({"column.grains=200", "inclusion[1].depth=50", "inclusion[1].radius=2", "inclusion[1].mass_ratio=3"});
  const DefectiveColumn built = build_defective_column(s);
  const ColumnModel& m = built.model;
  CHECK_FALSE(built.report.relaxed);  // exact: the sum rule holds for any masses
  for (int z = 0; z < 200; ++z) CHECK(m.mass[m.row_of_depth(z)] == ((z >= 48 && z <= 52) ? 3.0 : 1.0));
  CHECK(built.report.inclusions[0].depth_top == 48);
  CHECK(built.report.mass_defects == 0);  // an inclusion is not a random defect
  // The paper's Eq. 2 written out here: a n δ^(n−1) = g Σ_{j above} m_j, grain by grain from the top.
  const ref::Law L{s.physics.n, s.physics.a};
  double above = 0.0;
  for (int row = 198; row >= 0; --row) {
    above += (m.depth_of_row(row + 1) >= 48 && m.depth_of_row(row + 1) <= 52) ? 3.0 : 1.0;
    const std::size_t c = std::size_t(row);  // the chain's contact c joins grains c and c + 1
    REQUIRE(m.ca[c] == row);
    CHECK(m.delta0[c] == Approx(ref::overlap_1d(L, s.physics.g, 1.0, above)).epsilon(1e-13));
  }
  CHECK(ground_state_residual(m) < 1e-12);
}

TEST_CASE("A 2D inclusion of radius 2 holds the 19 lattice sites within 2 r_c of its centre, relaxed to rest with its report") {
  const Scene s = scene({"column.dimension=2", "column.width=8", "column.grains=60", "inclusion[1].depth=20",
                         "inclusion[1].radius=2", "inclusion[1].mass_ratio=10"});
  const DefectiveColumn built = build_defective_column(s);
  const ColumnModel& m = built.model;
  // Shells of a triangular lattice: 6 at 1, 6 at √3, 6 at 2 (compaction pulls the rows in, never past 2).
  REQUIRE(built.report.inclusions.size() == 1);
  CHECK(built.report.inclusions[0].grains.size() == 19);
  CHECK(built.report.inclusions[0].depth_top == 18);     // two rows up: 2 (√3/2 − δ) < 2
  CHECK(built.report.inclusions[0].depth_bottom == 22);
  int heavy = 0;
  for (std::size_t i = 0; i < m.grain_count(); ++i) heavy += m.mass[i] == 10.0;
  CHECK(heavy == 19);
  REQUIRE(built.report.relaxed);
  CHECK(built.report.relaxation.converged);
  CHECK_FALSE(built.report.relaxation.reorganised);
  // Rest, including gravity: the net force on every free grain against the largest contact force.
  CHECK(ground_state_residual(m) < 1e-8);
}

TEST_CASE("A 2D cavity of one grain is removed and the column holds it, and one of seven grains is refused by key, with the report") {
  const std::vector<std::string> base = {"column.dimension=2", "column.width=8", "column.grains=60", "inclusion[1].depth=30",
                                         "inclusion[1].void=true"};
  const DefectiveColumn built = build_defective_column(scene(base));
  int gone = 0;
  for (std::size_t i = 0; i < built.model.grain_count(); ++i) gone += !built.model.present[i];
  CHECK(gone == 1);
  CHECK(built.report.cavity_grains == 1);
  CHECK(built.report.voids == 0);  // not counted among the random voids
  CHECK(built.report.relaxation.converged);
  // Radius 1: a grain and its six neighbours. Frictionless grains do not arch over a hole that wide.
  auto wide = base;
  wide.push_back("inclusion[1].radius=1");
  try {
    build_defective_column(scene(wide));
    FAIL("a cavity of 7 grains was accepted");
  } catch (const SceneError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("key 'inclusion[1].void'") &&
                             Catch::Matchers::Contains("cannot hold its cavity of 7 grains"));
  }
}

TEST_CASE("The random defects of a column stay where they were when an inclusion is added (the reference is the same column)") {
  const std::vector<std::string> base = {"column.dimension=2", "column.width=8", "column.grains=120", "defects.void_fraction=0.02",
                                         "defects.seed=3"};
  auto with = base;
  with.push_back("inclusion[1].depth=60");
  with.push_back("inclusion[1].mass_ratio=3");
  const DefectiveColumn a = build_defective_column(scene(base)), b = build_defective_column(scene(with));
  CHECK(a.report.void_sites == b.report.void_sites);
  CHECK(a.report.voids > 0);
}
