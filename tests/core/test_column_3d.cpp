// 3D columns (fcc and hcp) through the whole run: the prepared column is an exact rest
// state of the integrated equations, a weak pulse travels at the c0(z) of physics.md's 3D
// plane-wave formula (written out again here), and what the kind cannot do yet is refused
// by key.
#include <catch2/catch.hpp>

#include <cmath>

#include "../reference/c0_reference.hpp"
#include "helpers.hpp"
#include "model/column.hpp"
#include "run/checkpoint.hpp"
#include "run/simulation.hpp"
#include "builder/defects.hpp"

using namespace gp;
using Catch::Matchers::Contains;

namespace {

std::vector<std::string> column_3d(const char* stacking, int layers = 400) {
  return {"column.dimension=3", "column.width=4", "column.breadth=4", "column.grains=" + std::to_string(layers),
          std::string("column.stacking=\"") + stacking + "\"", "analysis.fit_from=30", "analysis.fit_to=300"};
}

// physics.md's 3D plane-wave c0 (tests/reference/c0_reference.hpp, written out from the formula).
double c0_3d(double n, double a, double g, double m, double z) { return ref::c0_3d(ref::Law{n, a}, g, m, z); }

}  // namespace

TEST_CASE("A 3D column at rest stays exactly at rest: every acceleration of the prepared state is zero, fcc and hcp") {
  for (const char* st : {"fcc", "hcp"}) {
    auto o = column_3d(st, 60);
    o.push_back("impulse.velocity=1e-300");  // effectively no kick: the surface layer stays put to round-off
    o.push_back("run.active_region=false");
    Simulation sim(test::scene_with(o));
    const ColumnState& s = sim.state();
    const ColumnModel& m = sim.model();
    REQUIRE(m.dimension == 3);
    REQUIRE(s.uy.size() == m.grain_count());
    const std::size_t top = std::size_t(m.rows - 1) * m.layer_size();
    double worst = 0;
    for (std::size_t i = 0; i < top; ++i) worst = std::max({worst, std::fabs(s.ax[i]), std::fabs(s.ay[i]), std::fabs(s.az[i])});
    INFO(st);
    CHECK(worst == 0.0);
    CHECK(sim.stats().ground_state_residual < 1e-12);
  }
}

TEST_CASE("3D weak pulse, n = 5/2, fcc and hcp: c/c0 within 0.5 percent at depths 100 and 300 and the slope within 0.01 of 1/6") {
  for (const char* st : {"fcc", "hcp"}) {
    Simulation sim(test::scene_with(column_3d(st)));
    while (!sim.finished()) sim.advance(100000);
    REQUIRE(sim.status() == RunStatus::Completed);
    INFO(st);
    for (double z : {100.0, 300.0}) {
      const SpeedPoint p = sim.speed_at(z);
      const double ref = c0_3d(2.5, 1e4, 0.01, 1.0, z);
      INFO("z = " << z << ": c = " << p.c << ", c0 = " << ref);
      CHECK(std::fabs(p.c / ref - 1) < 5e-3);
    }
    const PowerLawFit f = sim.fit();
    INFO("slope " << f.slope << " ± " << f.slope_err);
    CHECK(std::fabs(f.slope - 1.0 / 6.0) < 0.01);
    // The pristine symmetric column keeps its symmetry exactly.
    CHECK(sim.stats().sideways_ke_max == 0.0);
  }
}

// n = 6 needs depth: a v = 0.01 kick is not yet weak near the surface (c/c0 − 1 = +1.3 % at z = 100),
// and c/c0 approaches 1 from above. In 4 × 4 × 1500 (a = 1e10, fit z = 100–1100, one run, bit-
// reproducible) it measured slope 0.3954 and c/c0 = 1.0048 / 1.0016 at z = 300 / 1000: the
// deliverable's bands (±0.01, 0.5 % from z = 300) hold, at z = 300 by a margin of 0.02 %.
TEST_CASE("3D weak pulse, n = 6, in a deep column: the slope within 0.01 of 2/5, c/c0 within 0.5 percent at depths 300 and 1000, approaching 1 from above") {
  auto o = column_3d("fcc", 1500);
  for (const char* k : {"physics.n=6", "physics.a=1e10", "analysis.fit_from=100", "analysis.fit_to=1100"}) o.push_back(k);
  Simulation sim(test::scene_with(o));
  while (!sim.finished()) sim.advance(100000);
  REQUIRE(sim.status() == RunStatus::Completed);
  double previous = INFINITY;
  for (double z : {300.0, 1000.0}) {
    const SpeedPoint p = sim.speed_at(z);
    const double ratio = p.c / c0_3d(6, 1e10, 0.01, 1.0, z);
    INFO("z = " << z << ": c/c0 = " << ratio);
    CHECK(std::fabs(ratio - 1) < 5e-3);
    CHECK(ratio > 1);
    CHECK(ratio < previous);
    previous = ratio;
  }
  const PowerLawFit f = sim.fit();
  INFO("slope " << f.slope << " ± " << f.slope_err);
  CHECK(std::fabs(f.slope - 0.4) < 0.01);
  CHECK(sim.stats().sideways_ke_max == 0.0);
}

TEST_CASE("A 3D run resumed from its checkpoint ends bit-identical to the uninterrupted run") {
  auto o = column_3d("fcc", 120);
  o.push_back("analysis.fit_from=10");
  o.push_back("analysis.fit_to=90");
  o.push_back("impulse.sideways_noise=1e-9");  // y and x motion both in the state
  Simulation a(test::scene_with(o));
  a.advance(800);
  const Checkpoint c = a.checkpoint();
  while (!a.finished()) a.advance(100000);
  Simulation b(test::scene_with(o));
  b.restore(c);
  while (!b.finished()) b.advance(100000);
  CHECK(b.state().uy.size() == b.model().grain_count());
  CHECK(state_hash(b.state()) == state_hash(a.state()));
}

TEST_CASE("What a 3D column cannot do is refused by key: odd breadth, narrow width, dopri5, too many voids, an unknown stacking, while pictures are accepted") {
  auto refused = [](std::vector<std::string> extra) {
    auto o = column_3d("fcc");
    o.insert(o.end(), extra.begin(), extra.end());
    try {
      test::scene_with(o);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused({"column.breadth=5"}), Contains("column.breadth") && Contains("even"));
  CHECK_THAT(refused({"column.width=2"}), Contains("column.width") && Contains("≥ 3"));
  CHECK_THAT(refused({"integrator.method=\"dopri5\""}), Contains("integrator.method"));
  CHECK_THAT(refused({"defects.void_fraction=0.2"}), Contains("defects.void_fraction") && Contains("0.125"));
  CHECK(refused({"render.movie=\"a.mp4\"", "render.frames=\"f\""}) == "accepted");  // drawn cut open (render/)
  CHECK_THAT(refused({"column.stacking=\"bcc\""}), Contains("column.stacking") && Contains("fcc|hcp"));
}

TEST_CASE("3D voids and mass defects: the damped relaxation settles the column to a rest state balanced to 1e-12, and the pulse still runs") {
  for (const char* defects : {"defects.void_fraction=0.05", "defects.mass_fraction=0.3"}) {
    auto o = column_3d("fcc", 120);
    o.push_back(defects);
    o.push_back("defects.mass_ratio=2");
    o.push_back("analysis.fit_from=10");
    o.push_back("analysis.fit_to=90");
    Simulation sim(test::scene_with(o));
    const DefectReport& d = sim.defects();
    INFO(defects << ": " << d.relaxation.summary());
    REQUIRE(d.relaxed);
    CHECK(d.relaxation.converged);
    CHECK_FALSE(d.relaxation.void_closed);
    CHECK(d.relaxation.force_residual < 1e-12);
    CHECK(sim.stats().ground_state_residual < 1e-12);
    // Independent check of the rest state: every present free grain's net static force,
    // summed here from the stored bonds and gravity (the residual the stepper adds included).
    const ColumnModel& m = sim.model();
    std::vector<double> fx(m.grain_count()), fy(m.grain_count()), fz(m.grain_count());
    double fmax = 0;
    for (std::size_t c = 0; c < m.contact_count(); ++c) {
      fmax = std::max(fmax, m.f0[c]);
      fx[m.cb[c]] += m.f0x[c], fy[m.cb[c]] += m.f0y[c], fz[m.cb[c]] += m.f0z[c];
      fx[m.ca[c]] -= m.f0x[c], fy[m.ca[c]] -= m.f0y[c], fz[m.ca[c]] -= m.f0z[c];
    }
    double worst = 0;
    for (std::size_t i = 0; i < m.grain_count(); ++i)
      if (m.inv_mass[i] > 0 && m.present[i])
        worst = std::max(worst, std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + std::pow(fz[i] - m.mass[i] * m.g, 2)));
    CHECK(worst / fmax < 1e-12);
    if (std::string(defects).find("void") != std::string::npos) CHECK(d.voids > 0);
    else CHECK(d.mass_defects > 0);
    while (!sim.finished()) sim.advance(100000);
    CHECK(sim.status() == RunStatus::Completed);
  }
}
