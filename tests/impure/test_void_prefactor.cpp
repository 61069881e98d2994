// The void prefactor (Fig. 9): does c = A z^(1/6) with voids follow the paper's A/A0 = 1 − ε or the
// independent calculation's A/A0 = 1 − 1.2 ε (physics.md)? Decided here at the precision of the
// quick set's columns (2D, W = 8, 300 rows, n = 5/2, a = 1e4, v = 0.01, ε = 0 … 12.5 %, c(z) fitted
// over z = 20–220), with eight void placements (defects.seed = 1 … 8) per ε, both protocols:
//   fixed exponent: A from ln A = mean(ln c − ln z / 6) (Fig. 9's panel b);
//   free exponent:  A = e^intercept of the log–log fit c = A z^b (the paper's protocol).
// For each placement k is the slope of A/A0 against 1 − ε (A/A0 = (1 − k) + k (1 − ε)); k ± σ below
// is the mean over placements and its standard error from their scatter (not a nominal fit error).
//
// Measured (this machine, 8 placements): fixed k = 1.234 ± 0.011 (σ_seed = 0.030, R² ≥ 0.991 for
// every placement); free k = 1.041 ± 0.053 (σ_seed = 0.149); paired difference fixed − free =
// 0.19 ± 0.046. Elsewhere (scratch runs, same protocols): 600 rows, z = 40–440, 6 placements: fixed
// 1.245 ± 0.007, free 1.20 ± 0.045; 1000 rows, z = 30–740 (the full set), 3 placements: fixed 1.204 ±
// 0.016, free 1.13 ± 0.13 (σ_seed = 0.22; seed 1 alone gives 1.03, the "≈ 1.0" of physics.md).
//
// What that decides at this precision:
//   - fixed exponent: the paper's 1.0 is excluded (> 3σ, measured ~20σ); the independent 1.2 is a
//     single placement, so it is compared within 3 σ_seed (its own scatter) — measured 1.1 σ_seed;
//   - free exponent: NOT decided. 1.0 is 0.8σ away, 1.2 is 3.0σ: eight placements of 300 rows
//     cannot separate them at 3σ both ways (that needs σ ≤ 0.033, i.e. ≥ 20 placements at σ_seed =
//     0.15), and the free k moves with the fit range (1.04 at z = 20–220, 1.20 at 40–440). The test
//     only asserts that it lies within 3σ of the interval [1.0, 1.2];
//   - the protocols differ on these columns (paired, > 3σ): holding the exponent makes k larger,
//     as physics.md says (A and the fitted exponent are correlated).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "figures/common.hpp"
#include "figures/config.hpp"
#include "figures/runs.hpp"

using namespace gp;

namespace {

struct MeanSe {
  double mean = 0, sd = 0, se = 0;
  int n = 0;
};
MeanSe mean_se(const std::vector<double>& v) {
  MeanSe m;
  m.n = int(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= m.n;
  double q = 0;
  for (double x : v) q += (x - m.mean) * (x - m.mean);
  m.sd = m.n > 1 ? std::sqrt(q / (m.n - 1)) : NAN;
  m.se = m.sd / std::sqrt(double(m.n));
  return m;
}

struct Prefactors {
  double eps = 0, fixed = 0, free = 0, free_exponent = 0;
};

Prefactors prefactors(const Simulation& s) {
  const auto& an = s.scene().analysis;
  std::vector<double> z, c;
  figures::profile_in_range(s, an.fit_from, an.fit_to, z, c);
  const auto fit = s.fit();
  return {s.defects().void_fraction, prefactor_at_fixed_exponent(z, c, 1.0 / 6.0).A, std::exp(fit.intercept), fit.slope};
}

}  // namespace

TEST_CASE("Void prefactor over 8 placements per ε (quick columns): exponent held at 1/6, k of A/A0 = 1 − kε is > 3σ above the paper's 1.0 and within 3σ_seed of the independent 1.2, the free-exponent k (paper's protocol) does not decide between them and is smaller than the fixed one by > 3σ") {
  const int seeds = 8;
  const auto cfg = figures::make_config(true);
  const auto catalogue = figures::all_runs(cfg);
  auto spec_of = [&](const std::string& name) {
    for (const auto& s : catalogue)
      if (s.name == name) return s;
    FAIL("no figure run " << name);
    return figures::RunSpec{};
  };
  std::vector<figures::RunSpec> specs{spec_of(figures::void_run(0))};
  for (int seed = 1; seed <= seeds; ++seed)
    for (double e : cfg.void_fractions) {
      if (e == 0) continue;
      auto s = spec_of(figures::void_run(e));
      s.name += "_seed" + std::to_string(seed);
      s.overrides.push_back("defects.seed=" + std::to_string(seed));
      specs.push_back(s);
    }
  const figures::RunSet runs(specs, 2, nullptr);
  const Prefactors p0 = prefactors(runs.sim(specs.front().name));
  std::printf("void prefactor: pristine A = %.4f (exponent 1/6), %.4f (free, b = %.4f)\n", p0.fixed, p0.free, p0.free_exponent);

  std::vector<double> k_fixed, k_free, k_diff, r2_fixed;
  int refused = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<double> x{1.0}, y_fixed{1.0}, y_free{1.0};
    for (double e : cfg.void_fractions) {
      if (e == 0) continue;
      const auto name = figures::void_run(e) + "_seed" + std::to_string(seed);
      if (!runs.ok(name)) {
        // Seen: seed 8, ε = 12.5 % — the front tracker loses the pulse at z ≈ 83 (issue 15, deliverable 1).
        std::printf("void prefactor: seed %d, ε = %g refused: %s\n", seed, e, runs.at(name).error.c_str());
        ++refused;
        continue;
      }
      const Simulation& s = runs.sim(name);
      const auto& r = s.defects().relaxation;
      INFO(name << ": relaxation " << r.summary());
      CHECK_FALSE(r.void_closed);
      CHECK_FALSE(r.reorganised);
      const Prefactors p = prefactors(s);
      x.push_back(1.0 - p.eps), y_fixed.push_back(p.fixed / p0.fixed), y_free.push_back(p.free / p0.free);
    }
    INFO("seed " << seed << ": " << x.size() - 1 << " void columns completed");
    REQUIRE(x.size() >= 5);  // at most one of five refused per placement
    const LinearFit f = linear_fit(x, y_fixed), g = linear_fit(x, y_free);
    std::printf("void prefactor: seed %d: k_fixed = %.4f (R^2 %.4f)  k_free = %.4f (R^2 %.4f)\n", seed, f.slope, f.r2, g.slope, g.r2);
    k_fixed.push_back(f.slope), k_free.push_back(g.slope), k_diff.push_back(f.slope - g.slope), r2_fixed.push_back(f.r2);
  }
  const MeanSe F = mean_se(k_fixed), R = mean_se(k_free), D = mean_se(k_diff);
  std::printf("void prefactor: %d placements, %d refused columns\n"
              "  exponent held at 1/6: k = %.3f ± %.3f (σ_seed %.3f): %.1fσ from the paper's 1.0, %.1fσ from 1.2 (%.1f σ_seed)\n"
              "  exponent free:        k = %.3f ± %.3f (σ_seed %.3f): %.1fσ from 1.0, %.1fσ from 1.2\n"
              "  fixed − free (paired): %.3f ± %.3f (%.1fσ)\n",
              seeds, refused, F.mean, F.se, F.sd, (F.mean - 1.0) / F.se, (F.mean - 1.2) / F.se, (F.mean - 1.2) / F.sd, R.mean, R.se,
              R.sd, (R.mean - 1.0) / R.se, (R.mean - 1.2) / R.se, D.mean, D.se, D.mean / D.se);
  INFO("fixed k = " << F.mean << " ± " << F.se << " (σ_seed " << F.sd << "); free k = " << R.mean << " ± " << R.se << " (σ_seed " << R.sd
                    << "); fixed − free = " << D.mean << " ± " << D.se);
  CHECK(refused <= 2);
  // The paper's claim that A(ε) is linear in 1 − ε holds placement by placement (measured R² ≥ 0.991).
  for (double r2 : r2_fixed) CHECK(r2 > 0.98);
  // Fixed exponent: decided against the paper's 1.0 …
  CHECK(F.mean - 1.0 > 3 * F.se);
  // … and consistent with the independent 1.2, a single placement whose own scatter is σ_seed.
  CHECK(std::fabs(F.mean - 1.2) < 3 * std::sqrt(F.se * F.se + F.sd * F.sd));
  // Free exponent: within 3σ of [1.0, 1.2] — consistent with both, deciding neither.
  WARN("free-exponent protocol at this precision: k = " << R.mean << " ± " << R.se << ", " << (R.mean - 1.0) / R.se << "σ from 1.0 and "
                                                        << (R.mean - 1.2) / R.se << "σ from 1.2: not decided");
  CHECK(R.mean > 1.0 - 3 * R.se);
  CHECK(R.mean < 1.2 + 3 * R.se);
  // The free protocol scatters more (measured σ_seed 0.15 against 0.03), and the protocols differ.
  CHECK(R.sd > 2 * F.sd);
  CHECK(D.mean > 3 * D.se);
}
