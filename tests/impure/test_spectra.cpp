#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "../reference/c0_reference.hpp"
#include "analysis/harmonic_chain.hpp"
#include "analysis/spectrum.hpp"
#include "helpers.hpp"
#include "sinks/summary.hpp"

using namespace gp;
using namespace gp::test;

TEST_CASE("Power spectrum normalisation: a sine's power integrates to its windowed mean square and peaks at its frequency") {
  const double dt = 0.01, w = 7.0, A = 0.3;
  std::vector<double> v;
  for (int j = 0; j < 20000; ++j) v.push_back(A * std::sin(w * j * dt + 0.4));
  const auto p = velocity_power_spectrum(v, dt);
  CHECK(p.integral() == Approx(A * A / 2).epsilon(0.01));
  std::size_t peak = 0;
  for (std::size_t k = 0; k < p.power.size(); ++k)
    if (p.power[k] > p.power[peak]) peak = k;
  CHECK(std::fabs(p.omega[peak] - w) <= p.d_omega);
}

TEST_CASE("A thermal harmonic chain reproduces Eq. (16): no power above 2ω0 (beyond the window's resolution), and 1/sqrt(4ω0² − ω²) within 10 % in between") {
  const double w0 = 1.3;
  // 8192 masses: 4096 distinct mode frequencies, many per resolution band of the 600-time record.
  const auto p = thermal_harmonic_chain_spectrum(w0, 8192, 32, 600.0);
  CHECK(power_fraction_above(p, 2 * w0 * 1.02) < 0.005);  // the window smears the edge singularity by ~its resolution
  // One chain's spectrum is a sum of discrete mode lines with random amplitudes, so
  // bands of 5 % of 2ω0 still scatter by ~7 % (measured; more probes of the same
  // chain do not help, they share its modes); the mean deviation is ~1 %.
  const auto s = band_average(p, 0.05 * 2 * w0);
  double dev = 0, signed_dev = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.omega.size(); ++k) {
    const double u = s.omega[k] / (2 * w0);
    if (u < 0.1 || u > 0.8) continue;
    const double r = s.power[k] / harmonic_chain_spectrum(s.omega[k], w0) - 1.0;
    dev += std::fabs(r), signed_dev += r;
    ++n;
  }
  INFO("mean |P/P_Eq16 − 1| = " << dev / n << ", mean P/P_Eq16 − 1 = " << signed_dev / n << " over " << n << " bands");
  CHECK(n >= 12);
  CHECK(dev / n < 0.10);
  CHECK(std::fabs(signed_dev / n) < 0.03);
}

namespace {
// q-quantile of the unit-area one-sided spectrum (2s/√π) exp(−ω²s²) of a Gaussian pulse
// exp(−t²/(2s²)): its cumulative power is erf(ωs), so ω_q = erf⁻¹(q)/s (bisection on std::erf).
double gaussian_quantile(double q, double s) {
  double lo = 0, hi = 10;
  for (int i = 0; i < 200; ++i) (std::erf(0.5 * (lo + hi)) < q ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi) / s;
}

// A synthetic grain record with known parts: a Gaussian pulse of width s at t0 (velocity −A),
// then, from t1 = t0 + 1.5 (after the passage window, which ends 6 FWHM = 1.41 after t0), a wake
// oscillating at Ω that rises smoothly and decays over 3 time units, and a slow settling drift
// ~1.5e-3 of the pulse's peak, like the column's (measured: ~3e-5 against a 0.02 peak).
struct Synthetic {
  double dt = 0.005, t0 = 10, s = 0.1, A = 0.02, t1 = 11.5, omega = 30, wake_amp = 1e-3, drift = 3e-5;
  std::vector<double> v;
  Synthetic() {
    for (int j = 0; j < 12000; ++j) {
      const double t = j * dt, u = t - t1;
      double x = -A * std::exp(-0.5 * (t - t0) * (t - t0) / (s * s));
      if (u > 0) x += wake_amp * std::sin(omega * u) * (1 - std::exp(-u / 0.05)) * std::exp(-u / 3.0) + drift * (1 - std::exp(-u)) / (1 + u / 10);
      v.push_back(x);
    }
  }
};
}  // namespace

// The passage window is flat over ±4 FWHM, so a Gaussian pulse inside it keeps its analytic
// spectrum: the periodogram is |FT|² sampled on the zero-padded grid Δω = 2π/(16 N Δt), and the
// quantiles are interpolated inside one bin, so they must agree within one bin width. The wake
// must show its own line at Ω with the drift's mean removed. The previous method (Hann from
// where |v| first exceeds 1e-3 of its peak to the end, mean kept) gives the pulse a weight of
// ~5e-4: its spectrum is the drift's and the wake's, which the last checks show.
TEST_CASE("A Gaussian pulse in a synthetic record: the passage window gives its analytic spectrum (quantiles within one bin, shape within 1e-6), the wake its line at Ω with the drift removed, the previous window neither") {
  const Synthetic syn;
  const PassageSpectra ps = passage_spectra(syn.v, syn.dt);
  REQUIRE(ps.passage.found);
  CHECK_FALSE(ps.passage.clipped);
  CHECK(std::fabs(double(ps.passage.peak) * syn.dt - syn.t0) <= syn.dt);
  const double fwhm = 2 * std::sqrt(2 * std::log(2.0)) * syn.s;  // 0.2355
  CHECK(ps.passage.fwhm == Approx(fwhm).epsilon(1e-3));  // linear interpolation between samples 0.005 apart
  const double bin = ps.pulse.d_omega;
  const std::size_t window = ps.passage.end - ps.passage.begin;
  CHECK(bin == Approx(2 * M_PI / (16.0 * double(window) * syn.dt)).epsilon(1e-12));
  for (double q : {0.5, 0.9, 0.99}) {
    const double w = frequency_containing(ps.pulse, q), w_exact = gaussian_quantile(q, syn.s);
    INFO("q = " << q << ": ω_q " << w << ", analytic " << w_exact << ", bin " << bin);
    CHECK(std::fabs(w - w_exact) < bin);
  }
  // Bin 0 holds only [0, Δω/2] (the one-sided convention does not double it): half the density.
  CHECK(ps.pulse.power[0] == Approx(0.5 * 2 * syn.s / std::sqrt(M_PI)).epsilon(1e-6));
  double worst = 0;
  for (std::size_t k = 1; k < ps.pulse.omega.size(); ++k) {
    const double w = ps.pulse.omega[k], exact = 2 * syn.s / std::sqrt(M_PI) * std::exp(-w * w * syn.s * syn.s);
    if (exact > 1e-3 * 2 * syn.s / std::sqrt(M_PI)) worst = std::max(worst, std::fabs(ps.pulse.power[k] / exact - 1));
  }
  INFO("worst relative deviation of the pulse's spectrum from (2s/√π) exp(−ω²s²), down to 1e-3 of its peak: " << worst);
  CHECK(worst < 1e-6);
  // The wake: 90 % of its power within Ω ± 4 (its decay over 3 time units broadens the line by ~1/3),
  // almost none below Ω/4 (the drift's DC is removed).
  REQUIRE(!ps.wake.power.empty());
  double near = 0, low = 0, all = 0;
  for (std::size_t k = 0; k < ps.wake.omega.size(); ++k) {
    all += ps.wake.power[k];
    if (std::fabs(ps.wake.omega[k] - syn.omega) < 4) near += ps.wake.power[k];
    if (ps.wake.omega[k] < syn.omega / 4) low += ps.wake.power[k];
  }
  INFO("wake: within Ω ± 4: " << near / all << ", below Ω/4: " << low / all << ", mean removed " << ps.wake_mean);
  CHECK(near / all > 0.9);
  CHECK(low / all < 0.02);
  CHECK(ps.pulse_energy == Approx(syn.A * syn.A * syn.s * std::sqrt(M_PI)).epsilon(1e-6));  // ∫ v² dt of the Gaussian
  // The previous window: the same record, Hann from the arrival (1e-3 of the peak) to the end.
  const PowerSpectrum old = velocity_power_spectrum(syn.v, syn.dt, first_significant_sample(syn.v, 1e-3));
  const double old50 = frequency_containing(old, 0.5);
  INFO("previous window: ω50 = " << old50 << " against the pulse's " << gaussian_quantile(0.5, syn.s));
  CHECK(std::fabs(old50 / gaussian_quantile(0.5, syn.s) - 1) > 0.5);
}

// The paper: single-grain spectra during a pulse approach Eq. (16) as z grows. physics.md: an
// independent calculation found they do not. Measured (1D, n = 5/2, v = 0.05), on the pulse
// (passage window) and the wake after it:
//   pulse ω99/2ω0(z) = 0.602 (z = 100) and 0.174 (z = 1600): ω99 falls with depth while 2ω0
//     grows; Eq. (16) puts 99 % of the power below 2ω0 sin(0.99 π/2) = 0.9999 · 2ω0 at every z.
//   pulse power above ω0(z): 3.0e-2 (z = 100), 1.2e-8 (z = 1600); Eq. (16): 2/3.
//   wake ω99 = 32.65 and 32.57 (z = 100, 800; the record ends too soon after z = 1600 for a
//     wake of 20 FWHM): 0.98 × the surface's 2ω0(z = 1) = 33.24; the wake's ω99 stays within
//     2.5 % of it at every depth of Fig. 8 (full set 0.974–0.986) while 2ω0(z) = 72 → 114.
// Bands: ω99/2ω0 at z = 1600 < 0.25 (1.4× the measured, 4× below Eq. 16); at z = 100 within
// 0.55–0.66 (±0.05: the window's own sensitivity is 0.2 %, the rest is room for the integrator
// tolerance); power above ω0 < 0.05 at z = 100 and < 1e-6 at 1600 (decades below 2/3); wake
// ω99 within 0.9–1.05 of 2ω0(z = 1), computed here from the sum rule (Eq. 16 at z = 100 would
// put it at 2ω0(100)/2ω0(1) = 100^(1/6) = 2.15).
TEST_CASE("Pulse spectra (1D, n = 5/2, v = 0.05): the pulse's 99 % frequency falls from 0.60 to below 0.25 of 2ω0(z) between z = 100 and 1600, the wake's stays at the surface's 2ω0(z = 1) within 0.9–1.05 (Eq. 16: 0.9999 · 2ω0(z))") {
  Simulation sim(scene_with({"column.grains=1800", "run.until_depth=1700", "analysis.fit_to=1400", "impulse.velocity=0.05",
                             "analysis.spectra_depths=[100, 800, 1600]"}));
  run_to_end(sim);
  const auto& tr = sim.velocity_traces();
  REQUIRE(tr.size() == 3);
  const ref::Law L{2.5, 1e4};
  const double surface_cut = 2 * ref::c0_1d(L, 0.01, 1.0, 1.0);  // the contact below the top grain carries one grain
  double ratio[3], above_w0[3];
  for (int i = 0; i < 3; ++i) {
    const PassageSpectra ps = passage_spectra(tr[i].vz, tr[i].interval);
    REQUIRE(ps.passage.found);
    CHECK_FALSE(ps.passage.clipped);
    const double w0 = ref::c0_1d(L, 0.01, 1.0, tr[i].depth);  // ω0 = sqrt(k/m) of the contact carrying z grains
    ratio[i] = frequency_containing(ps.pulse, 0.99) / (2 * w0);
    above_w0[i] = power_fraction_above(ps.pulse, w0);
    const double wake99 = ps.wake.power.empty() ? NAN : frequency_containing(ps.wake, 0.99);
    std::printf("spectrum z = %g: pulse w99/2w0 = %.3f, above w0 %.2e; wake w99 = %.2f (surface 2w0 %.2f)\n", tr[i].depth, ratio[i],
                above_w0[i], wake99, surface_cut);
    INFO("z = " << tr[i].depth << ": pulse ω99/2ω0 " << ratio[i] << ", wake ω99 " << wake99 << " (surface 2ω0 " << surface_cut << ")");
    if (tr[i].depth < 1000) {
      REQUIRE(!ps.wake.power.empty());
      CHECK(wake99 > 0.9 * surface_cut);
      CHECK(wake99 < 1.05 * surface_cut);
    }
  }
  CHECK(ratio[0] > 0.55);
  CHECK(ratio[0] < 0.66);
  CHECK(ratio[1] < ratio[0]);
  CHECK(ratio[2] < ratio[1]);
  CHECK(ratio[2] < 0.25);
  CHECK(above_w0[0] < 0.05);
  CHECK(above_w0[2] < 1e-6);
}

TEST_CASE("Nothing is recorded for spectra or kinetic-energy profiles unless the scene asks") {
  Simulation sim(scene_with({"column.grains=400", "run.until_depth=300", "analysis.fit_to=250"}));
  run_to_end(sim);
  CHECK(sim.velocity_traces().empty());
  CHECK(sim.kinetic_profiles().empty());
}

TEST_CASE("summary.json carries the spectra (ω0 = the reference sqrt(k/m) at z to 1e-12) and kinetic-energy profiles the scene asked for, and no such keys otherwise") {
  Simulation sim(scene_with({"column.grains=400", "run.until_depth=300", "analysis.fit_to=250", "impulse.velocity=0.05",
                             "analysis.spectra_depths=[50, 200]", "analysis.ke_profile_times=[1, 3]"}));
  run_to_end(sim);
  const auto j = make_summary(sim, "completed", 0.0);
  REQUIRE(j.contains("spectra"));
  const auto& rows = j["spectra"]["depths"];
  REQUIRE(rows.size() == 2);
  const ref::Law L{2.5, 1e4};
  for (const auto& r : rows) {
    INFO("z = " << r["z"]);
    // ω0 = sqrt(k/m) of the contact carrying z grains (the program's depth convention, the
    // contact above the grain at depth z), from physics.md's sum rule written out
    // (tests/reference), not the program's c0_pristine. Closed forms on both sides: 1e-12.
    const double w0 = ref::c0_1d(L, 0.01, 1.0, r["z"].get<double>());
    CHECK(std::fabs(r["omega0"].get<double>() / w0 - 1) < 1e-12);
    CHECK(std::fabs(r["cutoff_2omega0"].get<double>() / (2 * w0) - 1) < 1e-12);
    std::printf("summary spectrum z = %g: omega_99/2w0 = %.3f, fraction above 2w0 %.3e\n", r["z"].get<double>(),
                r["omega_99"].get<double>() / (2 * w0), r["fraction_above_2omega0"].get<double>());
    // The pulse (its passage window) carries less than the local cutoff 2ω0 (physics.md). Measured
    // at z = 50 / 200: ω99/2ω0 = 0.79 / 0.45 (bound: the cutoff itself), power above 2ω0 1.6e-3 / 1.5e-6
    // (bound 1e-2, 6× the shallower; and it falls by three decades between them: bound one decade).
    CHECK(r["omega_99"].get<double>() < r["cutoff_2omega0"].get<double>());
    CHECK(r["fraction_above_2omega0"].get<double>() < 1e-2);
    CHECK(r.contains("wake"));
  }
  CHECK(rows[1]["fraction_above_2omega0"].get<double>() < 0.1 * rows[0]["fraction_above_2omega0"].get<double>());
  REQUIRE(j["ke_profiles"].size() == 2);
  CHECK(j["ke_profiles"][0]["ke_by_depth"].size() == 400);
  CHECK(human_summary(j).find("spectrum at z = 200") != std::string::npos);

  Simulation plain(scene_with({"column.grains=400", "run.until_depth=300", "analysis.fit_to=250"}));
  run_to_end(plain);
  const auto k = make_summary(plain, "completed", 0.0);
  CHECK_FALSE(k.contains("spectra"));
  CHECK_FALSE(k.contains("ke_profiles"));
}
