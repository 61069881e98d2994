// The 3D layer kernel against the contact-list kernel: the same trajectory bit for bit
// (fcc and hcp; pristine, with voids and with mass defects; n = 5/2 and 6), on any
// number of threads, and the fallback (with its reason) where the pattern does not fit.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "columns.hpp"
#include "run/simulation.hpp"

using namespace gp;
using Catch::Matchers::Contains;

namespace {

// The prepared model of a 3D scene (voids and mass defects relaxed by the builder). n = 6 grains
// get a = 1e10 (overlaps ~1e-3, as in the deep n = 6 tests): at the default a = 1e4 their bottom
// overlaps reach 0.07 r_c and a voided column genuinely reorganises, which the builder refuses.
ColumnModel model_3d(const char* stacking, const char* n, std::vector<std::string> extra, int width = 8) {
  std::vector<std::string> o = {"column.dimension=3",
                                "column.width=" + std::to_string(width),
                                "column.breadth=8",
                                "column.grains=40",
                                std::string("column.stacking=\"") + stacking + "\"",
                                std::string("physics.n=") + n,
                                std::string("physics.a=") + (std::string(n) == "6" ? "1e10" : "1e4"),
                                "run.until_depth=10",
                                "analysis.fit_from=2",
                                "analysis.fit_to=8"};
  o.insert(o.end(), extra.begin(), extra.end());
  Simulation sim(parse_scene(default_scene_text(), "<test>", o));
  return sim.model();
}

// A kick that breaks every symmetry of the top layer: each grain moves down at its own
// speed and sideways in x and y.
void kick_3d(const ColumnModel& m, ColumnState& s, double v) {
  const std::size_t top = std::size_t(m.rows - 1) * m.layer_size();
  for (int i = 0; i < m.layer_size(); ++i) {
    s.vz[top + i] = -v * (1.0 + 0.07 * i);
    s.vx[top + i] = 0.2 * v * std::sin(1.7 * i + 0.3);
    s.vy[top + i] = 0.2 * v * std::cos(0.9 * i + 0.1);
  }
}

ColumnState run_3d(const ColumnModel& m, Method method, bool contact_list, int threads, int steps = 1200) {
  StepConfig cfg{method, 2e-3, true, 8, threads};
  cfg.force_contact_list = contact_list;
  cfg.min_grains_per_thread = 1;
  Stepper st(m, cfg);
  ColumnState s = make_rest_state(m);
  kick_3d(m, s, 0.05);
  st.prepare(s);
  for (int k = 0; k < steps; ++k) st.step(s);
  return s;
}

}  // namespace

TEST_CASE("The 3D layer kernel's trajectory equals the contact list's bit for bit: fcc and hcp, pristine, voids, mass defects, n = 2.5 and 6") {
  test::FlushDenormals ftz;
  for (const char* st : {"fcc", "hcp"})
    for (const char* n : {"2.5", "6"})
      for (const std::vector<std::string>& extra :
           {std::vector<std::string>{}, {"defects.void_fraction=0.05"}, {"defects.mass_fraction=0.3", "defects.mass_ratio=2"}}) {
        const ColumnModel m = model_3d(st, n, extra);
        INFO(st << " n = " << n << (extra.empty() ? " pristine" : " " + extra[0]));
        REQUIRE(Stepper(m, StepConfig{}).kernel_name() == "close-packed layers");
        const ColumnState a = run_3d(m, Method::Verlet, false, 1), b = run_3d(m, Method::Verlet, true, 1);
        CHECK(state_hash(a) == state_hash(b));
        // The kick reached below depth 10 (exactly at rest there otherwise) and set the column moving in x and y.
        double vy = 0, vz_deep = 0;
        for (double x : a.vy) vy = std::max(vy, std::fabs(x));
        for (std::size_t i = 0; i < std::size_t(m.rows - 11) * m.layer_size(); ++i) vz_deep = std::max(vz_deep, std::fabs(a.vz[i]));
        CHECK(vy > 1e-4);
        CHECK(vz_deep > 0.0);
      }
}

TEST_CASE("The 3D layer kernel's accelerations equal the contact-list kernel's for Gear3 and Yoshida4 trajectories") {
  test::FlushDenormals ftz;
  const ColumnModel m = model_3d("hcp", "2.5", {"defects.void_fraction=0.05"});
  for (Method method : {Method::Gear3, Method::Yoshida4}) {
    INFO(method_name(method));
    CHECK(state_hash(run_3d(m, method, false, 1, 600)) == state_hash(run_3d(m, method, true, 1, 600)));
  }
}

TEST_CASE("The 3D layer kernel's trajectory is bit-identical on 1, 2 and 3 threads") {
  test::FlushDenormals ftz;
  for (const char* st : {"fcc", "hcp"}) {
    const ColumnModel m = model_3d(st, "2.5", {"defects.void_fraction=0.05"});
    const std::uint64_t one = state_hash(run_3d(m, Method::Verlet, false, 1));
    INFO(st);
    CHECK(state_hash(run_3d(m, Method::Verlet, false, 2)) == one);
    CHECK(state_hash(run_3d(m, Method::Verlet, false, 3)) == one);
    CHECK(state_hash(run_3d(m, Method::Gear3, false, 2, 600)) == state_hash(run_3d(m, Method::Gear3, false, 1, 600)));
  }
}

TEST_CASE("A 3D column the layer kernel does not hold runs on the contact list and says why") {
  const ColumnModel m = model_3d("fcc", "2.5", {}, 6);
  const std::string name = Stepper(m, StepConfig{}).kernel_name();
  CHECK_THAT(name, Contains("contact list (3D)") && Contains("column.width = 6"));
  StepConfig requested;
  requested.force_contact_list = true;
  CHECK(Stepper(model_3d("fcc", "2.5", {}), requested).kernel_name() == "contact list (3D): requested");
}

