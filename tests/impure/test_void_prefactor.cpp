#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "helpers.hpp"

using namespace gp;
using namespace gp::test;

// Paper Eq. (17): c ∝ (1 − ε) z^(1/6) for ε ≤ 12.5 %. physics.md: an independent
// calculation finds the prefactor linear in ε but A/A0 ≈ 1 − 1.2 ε. Measured
// here (W = 8, H = 300, seed 1): R² = 0.994, A/A0 ≈ 1 − 1.26 ε (slope ± 0.05).
TEST_CASE("Void prefactor A(ε) of c = A z^(1/6) is linear in 1 − ε for ε ≤ 12.5 % (R² > 0.97), A/A0 ≈ 1 − kε with k in [0.9, 1.6]") {
  std::vector<double> one_minus, rel;
  double A0 = 0;
  for (double e : {0.0, 0.025, 0.05, 0.075, 0.10, 0.125}) {
    auto o = plus(column_2d(300, 20, 220), {"analysis.track_window=16", "analysis.window=0.2"});
    if (e > 0) o.push_back("defects.void_fraction=" + std::to_string(e));
    Simulation sim(scene_with(o));
    run_to_end(sim);
    std::vector<double> z, c;
    for (const auto& p : sim.speed_profile())
      if (p.depth >= 20 && p.depth <= 220) z.push_back(p.depth), c.push_back(p.c);
    const double A = prefactor_at_fixed_exponent(z, c, 1.0 / 6.0).A;
    if (e == 0) A0 = A;
    const double eps = e > 0 ? sim.defects().void_fraction : 0.0;
    one_minus.push_back(1.0 - eps);
    rel.push_back(A / A0);
    std::printf("void prefactor: eps = %.4f  A = %.4f  A/A0 = %.4f  (relaxation: %s)\n", eps, A, A / A0,
                e > 0 ? sim.defects().relaxation.summary().c_str() : "-");
  }
  const LinearFit f = linear_fit(one_minus, rel);
  std::printf("void prefactor: A/A0 = %.4f + %.4f (1 - eps), R^2 = %.4f, slope err %.3f  (paper: slope 1; independent: 1.2)\n",
              f.intercept, f.slope, f.r2, f.slope_err);
  INFO("A/A0 = " << f.intercept << " + " << f.slope << " (1 − ε), R² = " << f.r2);
  CHECK(f.r2 > 0.97);
  CHECK(f.slope > 0.9);
  CHECK(f.slope < 1.6);
}
