// The void prefactor (Fig. 9) over eight void placements per ε (defects.seed = 1 … 8) on the quick
// set's column (2D, W = 8, 300 rows, n = 5/2, a = 1e4, v = 0.01, ε = 2.5 … 12.5 %), read with the
// figure's own study (src/figures/void_study.hpp) and, independently, with the fits written out here.
// Both protocols: exponent held at 1/6 (ln A = mean(ln c) − mean(ln z)/6) and exponent free (the
// paper's least-squares c = A z^b); k is the slope of A/A0 against 1 − ε per placement, mean ± s.e.
// over placements.
//
// Measured (8 placements; seed 8 at ε = 12.5 % is refused — the fastest row stays among the
// surface's rattlers while the pulse leaves — so k is over 7), fit z = from–220:
//   from   L      held k           free k           db/dε            held − free     −L·db/dε
//   30   4.397  1.2247 ± 0.0120  0.758 ± 0.074   −0.120 ± 0.017   0.467 ± 0.071   0.527
//   40   4.541  1.2385 ± 0.0118  0.750 ± 0.070   −0.121 ± 0.017   0.489 ± 0.070   0.551
//   50   4.653  1.2523 ± 0.0097  0.829 ± 0.122   −0.103 ± 0.030   0.423 ± 0.126   0.477
//   60   4.744  1.2609 ± 0.0149  0.925 ± 0.126   −0.080 ± 0.029   0.336 ± 0.126   0.381
//   70   4.821  1.2722 ± 0.0142  0.996 ± 0.137   −0.064 ± 0.031   0.276 ± 0.136   0.310
// per-placement scatter σ_seed: held 0.026–0.039, free 0.19–0.36; corr(ln A, b) over placements
// −0.991 … −0.995. Over the fit starts the held k spans 0.048, the free one 0.247.
// What that decides, and the bands:
//   - held: the paper's k = 1 is ≥ 17 s.e. below at every start (band: > 10 s.e.); the value at
//     z = 30–220 within 3 s.e. of 1.225 (the band is the placements' own: ±0.036);
//   - free: k follows the fit start (0.75 → 1.00), held k moves 5 times less (band: 3 times);
//   - the protocols differ by the exponent: ln(A/A0)_free = ln(A/A0)_held − (b − b0)·L on every
//     column, so k_free recomputed from the held prefactors and b is k_free to 1e-9; linearised,
//     k_held − k_free = −L·db/dε to 10–13 %: with β = db/dε, (1 − kε)e^(−βεL) ≈ 1 − (k + βL)ε +
//     (kβL + (βL)²/2)ε², whose ε² term moves the fitted slope by ≈ ε_max(kβL + (βL)²/2) (0.063 of
//     the 0.527 at z = 30): band 20 %;
//   - A and b of the free fit move together: over placements corr(ln A, b) < −0.98 (one fit:
//     −L/√(L² + var ln z), computed here from the depths).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "figures/config.hpp"
#include "figures/runs.hpp"
#include "figures/void_study.hpp"

using namespace gp;
using figures::MeanSe;
using figures::mean_se;

namespace {

// The fits of one run over [from, to], written out: c at the study's depths, then least squares.
struct Fits {
  double ln_A_fixed = 0, ln_A_free = 0, b = 0;
};
Fits fits_here(const Simulation& s, double from, double to) {
  std::vector<double> x, y;
  for (double z : figures::study_depths(from, to)) x.push_back(std::log(z)), y.push_back(std::log(s.speed_at(z).c));
  const double n = x.size();
  double xm = 0, ym = 0;
  for (std::size_t i = 0; i < x.size(); ++i) xm += x[i] / n, ym += y[i] / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - xm) * (y[i] - ym), sxx += (x[i] - xm) * (x[i] - xm);
  return {ym - xm / 6.0, ym - sxy / sxx * xm, sxy / sxx};
}

// k of A/A0 = 1 − kε: least-squares slope of y against 1 − ε through (1, 1) and the points.
double k_of(const std::vector<double>& eps, const std::vector<double>& rel) {
  std::vector<double> x{1.0}, y{1.0};
  for (std::size_t i = 0; i < eps.size(); ++i) x.push_back(1 - eps[i]), y.push_back(rel[i]);
  double xm = 0, ym = 0;
  for (std::size_t i = 0; i < x.size(); ++i) xm += x[i] / x.size(), ym += y[i] / y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - xm) * (y[i] - ym), sxx += (x[i] - xm) * (x[i] - xm);
  return sxy / sxx;
}

}  // namespace

TEST_CASE("Void prefactor over 8 placements per ε (quick columns): with the exponent held k = 1.225 ± 3 s.e. and more than 10 s.e. above the paper's 1 at every fit start, the free-exponent k moves with the fit start more than 3 times as much, and k_held − k_free is −L·db/dε to 20 %") {
  const int seeds = 8;
  auto cfg = figures::make_config(true);
  auto& col = cfg.void_columns.front();
  col.seeds = seeds;
  std::set<std::string> wanted{figures::void_study_run(cfg, 0, 0, 1)};
  for (double e : col.void_fractions)
    for (int seed = 1; seed <= seeds; ++seed) wanted.insert(figures::void_study_run(cfg, 0, e, seed));
  std::vector<figures::RunSpec> specs;
  for (const auto& s : figures::all_runs(cfg))
    if (wanted.count(s.name)) specs.push_back(s);
  REQUIRE(specs.size() == 1 + 5 * seeds);
  const figures::RunSet runs(specs, 2, nullptr);
  const Simulation& pristine = runs.sim(figures::void_study_run(cfg, 0, 0, 1));

  int refused = 0;
  struct Run {
    const Simulation* sim;
    double eps_nominal;
    int seed;
  };
  std::vector<Run> voids;
  for (double e : col.void_fractions)
    for (int seed = 1; seed <= seeds; ++seed) {
      const auto name = figures::void_study_run(cfg, 0, e, seed);
      if (!runs.ok(name)) {
        std::printf("void prefactor: %s refused: %s\n", name.c_str(), runs.at(name).error.c_str());
        ++refused;
        continue;
      }
      const auto& r = runs.sim(name).defects().relaxation;
      INFO(name << ": " << r.summary());
      CHECK_FALSE(r.void_closed);
      CHECK_FALSE(r.reorganised);
      voids.push_back({&runs.sim(name), e, seed});
    }
  CHECK(refused <= 1);
  auto study = [&](double from, double to) {
    std::vector<figures::VoidSample> samples;
    std::vector<double> nominal;
    for (const auto& v : voids)
      samples.push_back({v.sim->defects().void_fraction, v.seed, figures::fit_over(*v.sim, from, to)}), nominal.push_back(v.eps_nominal);
    return figures::study_range(figures::fit_over(pristine, from, to), samples, nominal, from, to);
  };

  // The figure's numbers against the same numbers computed here, placement by placement.
  const double to = cfg.fit_to_defects;
  std::vector<figures::VoidRangeStudy> scan;
  for (double from : {30.0, 40.0, 50.0, 60.0, 70.0}) {
    const auto r = study(from, to);
    const Fits p0 = fits_here(pristine, from, to);
    std::vector<double> k_fixed, k_free;
    for (int seed = 1; seed <= seeds; ++seed) {
      std::vector<double> eps, rel_fixed, rel_free;
      for (const auto& v : voids)
        if (v.seed == seed) {
          const Fits f = fits_here(*v.sim, from, to);
          eps.push_back(v.sim->defects().void_fraction);
          rel_fixed.push_back(std::exp(f.ln_A_fixed - p0.ln_A_fixed)), rel_free.push_back(std::exp(f.ln_A_free - p0.ln_A_free));
        }
      if (eps.size() < col.void_fractions.size()) continue;  // a placement missing an ε is not in k
      k_fixed.push_back(k_of(eps, rel_fixed)), k_free.push_back(k_of(eps, rel_free));
    }
    const MeanSe F = mean_se(k_fixed), R = mean_se(k_free);
    // k_free again, from the held prefactors and the exponents alone (the identity, sample by sample).
    std::vector<double> k_free_identity;
    for (int seed = 1; seed <= seeds; ++seed) {
      std::vector<double> eps, rel;
      for (const auto& v : voids)
        if (v.seed == seed) {
          const Fits f = fits_here(*v.sim, from, to);
          eps.push_back(v.sim->defects().void_fraction);
          rel.push_back(std::exp(f.ln_A_fixed - p0.ln_A_fixed - (f.b - p0.b) * r.mean_ln_z));
        }
      if (eps.size() == col.void_fractions.size()) k_free_identity.push_back(k_of(eps, rel));
    }
    double L = 0, var = 0;
    const auto depths = figures::study_depths(from, to);
    for (double z : depths) L += std::log(z) / depths.size();
    for (double z : depths) var += std::pow(std::log(z) - L, 2) / depths.size();
    INFO("fit z = " << from << "–" << to);
    REQUIRE(r.k_fixed.n >= seeds - 1);
    CHECK(r.k_fixed.mean == Approx(F.mean).epsilon(1e-9));
    CHECK(r.k_fixed.se == Approx(F.se).epsilon(1e-6));
    CHECK(r.k_free.mean == Approx(R.mean).epsilon(1e-9));
    CHECK(r.k_free.se == Approx(R.se).epsilon(1e-6));
    CHECK(mean_se(k_free_identity).mean == Approx(R.mean).epsilon(1e-9));
    CHECK(r.mean_ln_z == Approx(L).epsilon(1e-12));
    CHECK(r.corr_fit == Approx(-L / std::sqrt(L * L + var)).epsilon(1e-12));
    // Decided: the paper's k = 1 is excluded with the exponent held.
    CHECK(r.k_fixed.mean - 1.0 > 10 * r.k_fixed.se);
    // The protocols differ by the exponent's response to ε (linearised identity, see above).
    CHECK(std::fabs(r.k_difference.mean - r.k_difference_from_beta) < 0.2 * std::fabs(r.k_difference_from_beta));
    CHECK(r.corr_placements < -0.98);
    // The free prefactor scatters over placements several times more than the held one.
    CHECK(R.sd > 3 * F.sd);
    std::printf("void prefactor: z = %g–%g (L = %.3f, pristine b = %.4f): held k = %.4f ± %.4f (sd %.4f), free k = %.4f ± %.4f (sd %.4f), "
                "db/dε = %.4f ± %.4f, held − free = %.4f ± %.4f, −L·db/dε = %.4f, corr(ln A, b) = %.4f\n",
                from, to, r.mean_ln_z, r.pristine.b, r.k_fixed.mean, r.k_fixed.se, r.k_fixed.sd, r.k_free.mean, r.k_free.se, r.k_free.sd,
                r.beta.mean, r.beta.se, r.k_difference.mean, r.k_difference.se, r.k_difference_from_beta, r.corr_placements);
    scan.push_back(r);
  }
  double lo_fixed = INFINITY, hi_fixed = -INFINITY, lo_free = INFINITY, hi_free = -INFINITY;
  for (const auto& r : scan) {
    lo_fixed = std::min(lo_fixed, r.k_fixed.mean), hi_fixed = std::max(hi_fixed, r.k_fixed.mean);
    lo_free = std::min(lo_free, r.k_free.mean), hi_free = std::max(hi_free, r.k_free.mean);
  }
  std::printf("void prefactor: over fit starts 30–70, held k spans %.4f, free k spans %.4f\n", hi_fixed - lo_fixed, hi_free - lo_free);
  // The decided number at z = 30–220, within the placements' own 3 s.e.
  INFO("held k at z = 30–220: " << scan.front().k_fixed.mean << " ± " << scan.front().k_fixed.se);
  CHECK(std::fabs(scan.front().k_fixed.mean - 1.225) < 3 * scan.front().k_fixed.se);
  // The free k follows the fit start; the held one moves far less.
  CHECK(hi_free - lo_free > 3 * (hi_fixed - lo_fixed));
}
