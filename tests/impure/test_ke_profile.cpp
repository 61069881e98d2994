#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "builder/defects.hpp"
#include "helpers.hpp"

using namespace gp;
using namespace gp::test;

namespace {
// Fraction of the kinetic energy within 40 rows behind to 10 ahead of the front.
double pulse_fraction(const Simulation& sim, const KineticProfile& p) {
  double front = 0, best = INFINITY;
  for (const auto& f : sim.front_track())
    if (std::fabs(f.time - p.time) < best) best = std::fabs(f.time - p.time), front = f.depth;
  double in = 0, total = 0;
  for (std::size_t z = 0; z < p.ke_by_depth.size(); ++z) {
    total += p.ke_by_depth[z];
    if (z + 40 >= front && z <= front + 10) in += p.ke_by_depth[z];
  }
  return in / total;
}
}  // namespace

// Paper Fig. 2: with voids a large fraction of the pulse energy is left behind as random motion near the surface.
TEST_CASE("Kinetic energy vs depth: the pristine pulse keeps > 95 % of it, with ε = 3.3 % voids the pulse keeps < 60 % by t = 4") {
  auto base = plus(column_2d(300, 20, 220), {"impulse.velocity=0.1", "analysis.track_window=16",
                                             "analysis.ke_profile_times=[1, 4]"});
  Simulation pristine(scene_with(base));
  Simulation voids(scene_with(plus(base, {"defects.void_fraction=0.033"})));
  run_to_end(pristine);
  run_to_end(voids);
  REQUIRE(pristine.kinetic_profiles().size() == 2);
  REQUIRE(voids.kinetic_profiles().size() == 2);
  for (const auto& p : voids.kinetic_profiles()) {
    CHECK(p.time >= p.requested_time);
    CHECK(p.time < p.requested_time + 2 * voids.time_step().dt);
    CHECK(p.ke_by_depth.size() == std::size_t(voids.model().rows));
  }
  const double fp = pulse_fraction(pristine, pristine.kinetic_profiles()[1]);
  const double fv = pulse_fraction(voids, voids.kinetic_profiles()[1]);
  std::printf("kinetic energy in the pulse at t = 4: pristine %.3f, voids (eps = %.4f) %.3f\n", fp, voids.defects().void_fraction, fv);
  CHECK(fp > 0.95);
  CHECK(fv < 0.60);
}
