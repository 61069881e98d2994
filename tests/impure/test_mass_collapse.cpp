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
// The mass-defect scene: W = 8 × 300 rows (2D) or 2000 grains (1D), a fraction f of the grains of
// mass `ratio` m (f = 0: pristine).
std::vector<std::string> mass_scene(int dim, double f, double ratio) {
  auto o = dim == 2 ? column_2d(300, 20, 220)
                    : std::vector<std::string>{"column.grains=2000", "run.until_depth=1800", "analysis.fit_from=30",
                                               "analysis.fit_to=1400"};
  o = plus(o, {"analysis.track_window=16", "analysis.window=0.2"});
  if (f > 0) o = plus(o, {"defects.mass_fraction=" + std::to_string(f), "defects.mass_ratio=" + std::to_string(ratio)});
  return o;
}
// c(z) at 16 depths per decade from `from_1d` (1D; 2D from z = 20) to 1400 (220), f = 0, 0.25, 0.5.
Curves curves(int dim, double ratio = 2.0, double from_1d = 30) {
  Curves out;
  for (double f : {0.0, 0.25, 0.5}) {
    Simulation sim(scene_with(mass_scene(dim, f, ratio)));
    run_to_end(sim);
    out.mbar.push_back(f > 0 ? sim.defects().mean_mass : 1.0);
    std::vector<double> r;
    for (double z : log_spaced_depths(dim == 2 ? 20 : from_1d, dim == 2 ? 220 : 1400, 16)) r.push_back(sim.speed_at(z).c);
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

// Light defects (issue 19): the same columns with grains of 0.5 m and 0.1 m. Eq. (18) does not care
// whether m̄ is above or below m: c ∝ m̄^(−1/3) with m̄ = 0.875, 0.75 (μ = 0.5) and 0.775, 0.55 (μ =
// 0.1). 1D from z = 100 (from 30 the shallow depths, where light grains rattle, scatter q by ±0.05
// between placements). Measured over placements (seeds 1–6): 1D μ = 0.5: q = 0.330, 0.324, 0.342,
// 0.331, 0.320, 0.346 (mean 0.332, σ_seed = 0.010); 1D μ = 0.1: 0.319, 0.315, 0.336, 0.314 (seeds 1,
// 2, 3, 5; seeds 4 and 6 stop: a light grain near the surface outruns the pulse), mean 0.321 ± 0.005,
// σ_seed = 0.010 — 2.4 standard errors below 1/3, a hint of a departure for very light grains, not
// decided by four placements; 2D μ = 0.5: 0.318, 0.304, 0.337, 0.312, 0.349, 0.352 (mean 0.329,
// σ_seed = 0.019). Bands for the one placement tested (seed 1): 3.5 σ_seed in 1D (±0.035), 3 σ_seed
// in 2D (±0.06); q = 1/2 and 1/6 lie ≥ 0.1 outside. The collapse: the scaled rms spread below half
// the unscaled one (measured 0.22–0.42 of it over the placements).
TEST_CASE("light mass defects (0.5 m in 1D and 2D, 0.1 m in 1D): c ∝ m̄^(−q) with q = 1/3 ± 0.035 (1D) and ± 0.06 (2D), and m̄^(1/3) c spreads less than half as much as c") {
  struct Case {
    int dim;
    double ratio, band;
  };
  for (const Case& k : {Case{1, 0.5, 0.035}, Case{1, 0.1, 0.035}, Case{2, 0.5, 0.06}}) {
    const Curves cv = curves(k.dim, k.ratio, 100);
    const auto cs = curve_spread(cv.scaled(1.0 / 3.0)), cr = curve_spread(cv.c);
    const Exponent e = mass_exponent(cv);
    report(k.dim == 1 ? (k.ratio == 0.5 ? "1D light 0.5" : "1D light 0.1") : "2D light 0.5", cv, cs, cr, e);
    INFO(k.dim << "D, μ = " << k.ratio << ": q = " << e.p << ", spread " << cs.rms_rel << " (unscaled " << cr.rms_rel << ")");
    CHECK(cv.mbar[2] == Approx(1.0 + 0.5 * (k.ratio - 1.0)).margin(2e-3));
    CHECK(e.depths >= 10);
    CHECK(std::fabs(e.p - 1.0 / 3.0) < k.band);
    CHECK(std::fabs(e.p - 0.5) > 0.1);
    CHECK(std::fabs(e.p - 1.0 / 6.0) > 0.1);
    CHECK(cs.rms_rel < 0.5 * cr.rms_rel);
  }
}

// Extreme masses must end cleanly. Heavy grains of 5 m near the surface (and light ones of 0.1 m in
// 2D, at fraction 0.5) keep moving faster than the pulse they let through — a heavy kicked grain is
// a heavy striker, a light one bounces — so the paper's front (the fastest row) stays at the
// surface while the pulse's leading edge goes on. The run must stop with the guard that says so
// (Simulation: the fastest row more than a pulse's width behind the edge), soon (measured: t = 2.6–
// 5.6, the edge 148–152 rows deep), with every sampled speed finite — never a NaN, never a run to
// run.max_time. (Leaving the kicked top row of pristine mass does not help: measured, the 1D and 2D
// columns of 5 m grains still stop this way.)
TEST_CASE("extreme mass ratios (5 m in 1D and 2D, 0.1 m at half the grains in 2D) end in the named lost-front stop before t = 10, with finite speeds, when the fastest row cannot follow the pulse") {
  struct Case {
    int dim;
    double f, ratio;
  };
  for (const Case& k : {Case{1, 0.5, 5.0}, Case{2, 0.5, 5.0}, Case{2, 0.5, 0.1}}) {
    INFO(k.dim << "D, f = " << k.f << ", μ = " << k.ratio);
    Simulation sim(scene_with(mass_scene(k.dim, k.f, k.ratio)));
    std::string why;
    try {
      run_to_end(sim);
    } catch (const NumericalFailure& e) {
      why = e.what();
    }
    INFO(why);
    CHECK(sim.status() == RunStatus::Failed);
    CHECK(why.find("fastest row") != std::string::npos);
    CHECK(why.find("behind the pulse's leading edge") != std::string::npos);
    CHECK(sim.state().time < 10.0);
    REQUIRE(!sim.front_track().empty());
    for (const auto& f : sim.front_track()) {
      CHECK(std::isfinite(f.speed));
      CHECK(std::isfinite(f.edge));
    }
    CHECK(sim.front_track().back().depth < 10.0);   // the fastest row: at the surface
    CHECK(sim.front_track().back().edge > 100.0);   // the pulse: far below it
  }
}
