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
// c(z) on common depths for mass fractions 0, 0.25, 0.5 of grains twice as heavy (m̄ = 1, 1.25, 1.5).
struct Curves {
  std::vector<double> mbar;
  std::vector<std::vector<double>> c;
  std::vector<std::vector<double>> scaled(double p) const {  // m̄^p c
    auto s = c;
    for (std::size_t f = 0; f < c.size(); ++f)
      for (auto& x : s[f]) x *= std::pow(mbar[f], p);
    return s;
  }
};
Curves curves(int dim) {
  Curves out;
  for (double f : {0.0, 0.25, 0.5}) {
    auto o = dim == 2 ? column_2d(300, 20, 220)
                      : std::vector<std::string>{"column.grains=2000", "run.until_depth=1800", "analysis.fit_from=30",
                                                 "analysis.fit_to=1400"};
    o = plus(o, {"analysis.track_window=16", "analysis.window=0.2"});
    if (f > 0) o = plus(o, {"defects.mass_fraction=" + std::to_string(f), "defects.mass_ratio=2"});
    Simulation sim(scene_with(o));
    run_to_end(sim);
    out.mbar.push_back(f > 0 ? sim.defects().mean_mass : 1.0);
    std::vector<double> r;
    for (double z : log_spaced_depths(dim == 2 ? 20 : 30, dim == 2 ? 220 : 1400, 16)) r.push_back(sim.speed_at(z).c);
    out.c.push_back(r);
  }
  return out;
}
// The exponent p of c ∝ m̄^(−p): least squares of ln c on ln m̄ at each depth, averaged over
// the depths; sd = their scatter. `stride`/`offset` pick an interleaved subset of depths.
struct Exponent {
  double p = 0, sd = 0;
  int depths = 0;
};
Exponent mass_exponent(const Curves& cv, int stride = 1, int offset = 0) {
  const std::size_t F = cv.c.size();
  double xm = 0, sxx = 0;
  for (double m : cv.mbar) xm += std::log(m) / F;
  for (double m : cv.mbar) sxx += (std::log(m) - xm) * (std::log(m) - xm);
  std::vector<double> p;
  for (std::size_t i = offset; i < cv.c[0].size(); i += stride) {
    bool ok = true;
    double ym = 0, sxy = 0;
    for (std::size_t f = 0; f < F; ++f) ok = ok && std::isfinite(cv.c[f][i]) && cv.c[f][i] > 0;
    if (!ok) continue;
    for (std::size_t f = 0; f < F; ++f) ym += std::log(cv.c[f][i]) / F;
    for (std::size_t f = 0; f < F; ++f) sxy += (std::log(cv.mbar[f]) - xm) * (std::log(cv.c[f][i]) - ym);
    p.push_back(-sxy / sxx);
  }
  Exponent e;
  e.depths = int(p.size());
  for (double x : p) e.p += x / p.size();
  for (double x : p) e.sd += (x - e.p) * (x - e.p);
  e.sd = std::sqrt(e.sd / (p.size() - 1));
  return e;
}
void report(const char* name, const Curves& cv, const CurveSpread& cs, const CurveSpread& cr, const Exponent& e) {
  std::printf("mass collapse %s: m̄ = %.4f %.4f %.4f; exponent p = %.4f (sd over %d depths %.4f; interleaved thirds %.4f %.4f %.4f); "
              "scaled spread max %.4f rms %.4f; unscaled max %.4f rms %.4f",
              name, cv.mbar[0], cv.mbar[1], cv.mbar[2], e.p, e.depths, e.sd, mass_exponent(cv, 3, 0).p, mass_exponent(cv, 3, 1).p,
              mass_exponent(cv, 3, 2).p, cs.max_rel, cs.rms_rel, cr.max_rel, cr.rms_rel);
  for (double q : {1.0 / 6.0, 0.5}) std::printf("; rms at p = %.3f: %.4f", q, curve_spread(cv.scaled(q)).rms_rel);
  std::printf("\n");
}
}  // namespace

// Eq. (18): c ∼ (m̄ z)^(1/6)/sqrt(m̄) = m̄^(−1/3) z^(1/6) for n = 5/2, so m̄^(1/3) c is one curve.
// With m̄ = 1, 1.25, 1.5 the unscaled speeds differ by 1 − 1.5^(−1/3) = 12.6 %.
//
// What decides the test is the exponent: p of c ∝ m̄^(−p), fitted at each depth. Measured
// (H = 300, 18 depths, 16 per decade, windows z(1 ± 0.2)): p = 0.3335, scatter over depths
// 0.043. Each window spans ~2.8 neighbouring depths, so ~6.4 are independent: standard error
// ≈ 0.043/√6.4 = 0.017 (conservative: the three interleaved thirds of the depths give 0.339,
// 0.324, 0.338); the band ±0.07 is 4 of them, and excludes c ∝ m̄^(−1/2) (inertia alone, the
// load not counted) and m̄^(−1/6) by > 5 standard errors.
// Spreads, measured: m̄^(1/3) c rms 2.46 % (max 4.05 %); unscaled rms 13.7 % (max 16.8 %); with
// p = 1/6 or 1/2, 7.0 % rms. Bands: rms < 3.5 % (1.4× the measurement, within 2×), max < 6 %
// (1.5×), and the scaled rms below 0.3 of the unscaled (measured 0.18).
TEST_CASE("2D mass defects: c ∝ m̄^(−p) with p = 1/3 ± 0.07 (Eq. 18), and m̄^(1/3) c(z) collapses to rms < 3.5 % (max < 6 %), under 0.3 of the unscaled spread (> 10 %)") {
  const Curves cv = curves(2);
  const auto cs = curve_spread(cv.scaled(1.0 / 3.0)), cr = curve_spread(cv.c);
  const Exponent e = mass_exponent(cv);
  report("2D", cv, cs, cr, e);
  CHECK(cs.depths >= 10);
  CHECK(std::fabs(e.p - 1.0 / 3.0) < 0.07);
  CHECK(cs.max_rel < 0.06);
  CHECK(cs.rms_rel < 0.035);
  CHECK(cs.rms_rel < 0.3 * cr.rms_rel);
  CHECK(cr.rms_rel > 0.10);
}

// 1D (2000 grains, 28 depths): the local speed of a disordered chain fluctuates more. Measured:
// p = 0.3373, scatter over depths 0.085, ~10 independent depths: standard error ≈ 0.027
// (interleaved thirds: 0.365, 0.339, 0.305); band
// ±0.1 (3.7 of them; still excludes 1/2 and 1/6 by > 6). m̄^(1/3) c rms 4.77 % (max 10.7 %),
// unscaled rms 14.2 %, at p = 1/6 or 1/2 ~8 %. Bands: rms < 6 % (1.26×, within 2×) and below
// 0.5 of the unscaled (measured 0.34).
TEST_CASE("1D mass defects: c ∝ m̄^(−p) with p = 1/3 ± 0.1 (Eq. 18), and m̄^(1/3) c(z) collapses to rms < 6 %, under 0.5 of the unscaled spread (> 10 %)") {
  const Curves cv = curves(1);
  const auto cs = curve_spread(cv.scaled(1.0 / 3.0)), cr = curve_spread(cv.c);
  const Exponent e = mass_exponent(cv);
  report("1D", cv, cs, cr, e);
  CHECK(cs.depths >= 20);
  CHECK(std::fabs(e.p - 1.0 / 3.0) < 0.1);
  CHECK(cs.rms_rel < 0.06);
  CHECK(cs.rms_rel < 0.5 * cr.rms_rel);
  CHECK(cr.rms_rel > 0.10);
}
