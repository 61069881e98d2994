#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "helpers.hpp"
#include "observers/speed_profile.hpp"

using namespace gp;
using namespace gp::test;

namespace {
// m̄^(1/3) c and c on common depths for each mass fraction.
void curves(int dim, std::vector<std::vector<double>>& scaled, std::vector<std::vector<double>>& raw) {
  for (double f : {0.0, 0.25, 0.5}) {
    auto o = dim == 2 ? column_2d(300, 20, 220)
                      : std::vector<std::string>{"column.grains=2000", "run.until_depth=1800", "analysis.fit_from=30",
                                                 "analysis.fit_to=1400"};
    o = plus(o, {"analysis.track_window=16", "analysis.window=0.2"});
    if (f > 0) o = plus(o, {"defects.mass_fraction=" + std::to_string(f), "defects.mass_ratio=2"});
    Simulation sim(scene_with(o));
    run_to_end(sim);
    const double mbar = f > 0 ? sim.defects().mean_mass : 1.0;
    std::vector<double> s, r;
    for (double z : log_spaced_depths(dim == 2 ? 20 : 30, dim == 2 ? 220 : 1400, 16)) {
      const double c = sim.speed_at(z).c;
      s.push_back(std::cbrt(mbar) * c), r.push_back(c);
    }
    scaled.push_back(s), raw.push_back(r);
  }
}
}  // namespace

// Eq. (18): c ∼ (m̄ z)^(1/6)/sqrt(m̄) for n = 5/2, so m̄^(1/3) c is one curve. With
// m̄ = 1, 1.25, 1.5 the unscaled speeds differ by up to 1 − 1.5^(−1/3) = 13 %;
// the local speed of a disordered column itself fluctuates by ~2–3 % rms over
// z(1 ± 0.2) (measured at H = 300), which sets the tolerance.
TEST_CASE("2D mass defects: m̄^(1/3) c(z) collapses within 6 % (max) and 3.5 % (rms), while c itself spreads by > 10 %") {
  std::vector<std::vector<double>> s, r;
  curves(2, s, r);
  const auto cs = curve_spread(s), cr = curve_spread(r);
  std::printf("mass collapse 2D: scaled spread max %.4f rms %.4f; unscaled max %.4f rms %.4f over %d depths\n", cs.max_rel,
              cs.rms_rel, cr.max_rel, cr.rms_rel, cs.depths);
  CHECK(cs.depths >= 10);
  CHECK(cs.max_rel < 0.06);
  CHECK(cs.rms_rel < 0.035);
  CHECK(cr.rms_rel > 0.10);
}

TEST_CASE("1D mass defects: m̄^(1/3) c(z) collapses within 6 % (rms), while c itself spreads by > 10 %") {
  std::vector<std::vector<double>> s, r;
  curves(1, s, r);
  const auto cs = curve_spread(s), cr = curve_spread(r);
  std::printf("mass collapse 1D: scaled spread max %.4f rms %.4f; unscaled max %.4f rms %.4f over %d depths\n", cs.max_rel,
              cs.rms_rel, cr.max_rel, cr.rms_rel, cs.depths);
  CHECK(cs.depths >= 20);
  CHECK(cs.rms_rel < 0.06);
  CHECK(cr.rms_rel > 0.10);
}
